# libFuzzer target over the front end; only with -DCTL_FUZZ=ON and clang, where the
# top-level CMakeLists instruments ctl_grammar and ctl_compiler. See smoke.sh.
if(NOT CTL_FUZZ)
  return()
endif()

add_executable(fuzz_parse fuzz_parse.cpp)
target_link_libraries(fuzz_parse PRIVATE ctl_compiler)
target_compile_options(fuzz_parse PRIVATE ${CTL_WARNINGS} ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
target_link_options(fuzz_parse PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
