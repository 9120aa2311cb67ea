# Benchmarks (Google Benchmark), not tests: nothing here is registered with ctest.
# Run: build/bench/bench_compile [--benchmark_repetitions=3]; figures are per CPU second.
add_executable(bench_compile bench_compile.cpp)
target_link_libraries(bench_compile PRIVATE ctl_compiler benchmark::benchmark)
target_compile_options(bench_compile PRIVATE ${CTL_WARNINGS})
