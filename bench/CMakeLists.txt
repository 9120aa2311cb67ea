# Benchmarks (Google Benchmark), not tests: nothing here is registered with ctest.
# Run: build/bench/bench_compile [--benchmark_repetitions=3]; figures are per CPU second.
add_executable(bench_compile bench_compile.cpp)
target_link_libraries(bench_compile PRIVATE ctl_test_scripts benchmark::benchmark)
target_compile_options(bench_compile PRIVATE ${CTL_WARNINGS})

# A plain driver (no Google Benchmark): frames of examples/procession.ctl, timed.
# Run: build/bench/bench_render [--frames N] [--width W] [--samples S] [--threads T] [SCRIPT]
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE ctl_test_scripts ctl_runtime CLI11::CLI11)
target_compile_options(bench_render PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_render PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Run: build/bench/bench_wire; `fps` is wire-frame frames per CPU second at 640 x 480.
add_executable(bench_wire bench_wire.cpp)
target_link_libraries(bench_wire PRIVATE ctl_test_scripts ctl_runtime benchmark::benchmark)
target_compile_options(bench_wire PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_wire PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Run: build/bench/bench_export [--repeat N]: the flagship exported to each format, CPU
# seconds and the ratio to writing its table.
add_executable(bench_export bench_export.cpp)
target_link_libraries(bench_export PRIVATE ctl_compiler ctl_runtime CLI11::CLI11)
target_compile_options(bench_export PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_export PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Run: build/bench/bench_check [--mb N] [--small-mb N] [--baseline CTL]; seconds and peak
# memory of parsing and checking generated scripts of N MB (a child process per step, and
# the built `ctl check`), of 1 MB to show linearity, and of another build's `ctl check` as
# the baseline of the same run. Target (issue 17): 10 MB checked in under 2 s and 500 MB.
add_executable(bench_check bench_check.cpp)
target_link_libraries(bench_check PRIVATE ctl_compiler CLI11::CLI11)
target_compile_options(bench_check PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_check PRIVATE CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(bench_check ctl)

# Recording manifest entries, before (a rewrite a frame) and after (the append-only log).
# Run: build/bench/bench_manifest [--entries 10000] [--baseline 1000] [--synced 200]
add_executable(bench_manifest bench_manifest.cpp)
target_link_libraries(bench_manifest PRIVATE ctl_runtime fmt::fmt CLI11::CLI11)
target_compile_options(bench_manifest PRIVATE ${CTL_WARNINGS})

# `ctl info` on a table of many objects and on a tenth of them (the baseline of the same
# run): `ratio` near 1 per object means linear. Run: build/bench/bench_info [--objects N]
add_executable(bench_info bench_info.cpp)
target_link_libraries(bench_info PRIVATE ctl_table fmt::fmt CLI11::CLI11)
target_compile_options(bench_info PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_info PRIVATE CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(bench_info ctl)

# `ctl watch --plan` on examples/procession.ctl: an edit saved → the plan view and the
# changed wire frames on disk (target < 200 ms), against a save that changes nothing and a
# full wire render in the same run, and with --baseline another build's ctl in turns.
# Run: build/bench/bench_watch [--edits N] [--width W] [--rounds R] [--baseline CTL]
add_executable(bench_watch bench_watch.cpp)
target_link_libraries(bench_watch PRIVATE fmt::fmt CLI11::CLI11)
target_compile_options(bench_watch PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_watch PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(bench_watch ctl)

# Run: build/bench/bench_lsp [--lines N] [--edits K]: `ctl lsp`'s re-check of a 1,000-line
# script after an edit, against checkText of the same text (issue 14: under 50 ms).
add_executable(bench_lsp bench_lsp.cpp)
target_link_libraries(bench_lsp PRIVATE ctl_lsp CLI11::CLI11)
target_compile_options(bench_lsp PRIVATE ${CTL_WARNINGS})

# Rays per CPU second on the flagship frames against a bare-Embree driver on the same
# primitives, tessellated (issue 11: target ratio >= 0.4), and a hash of each image.
# Run: build/bench/bench_trace [--width 256] [--samples 1] [--repeat 3] [SCRIPT FRAME]...
add_executable(bench_trace bench_trace.cpp)
target_link_libraries(bench_trace PRIVATE ctl_test_scripts ctl_runtime ctl_export embree
  PkgConfig::XXHASH CLI11::CLI11)
target_compile_options(bench_trace PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_trace PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The 1 → 2 thread speed-up on the flagship's frame 45 and a 24-frame sequence (issue 11).
# Run: build/bench/bench_threads [--width W] [--samples S] [--adaptive] [--rounds R]
#                                [--still-pairs P]
add_executable(bench_threads bench_threads.cpp)
target_link_libraries(bench_threads PRIVATE ctl_test_scripts ctl_runtime CLI11::CLI11)
target_compile_options(bench_threads PRIVATE ${CTL_WARNINGS})
target_compile_definitions(bench_threads PRIVATE CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
