# libFuzzer target over the front end; only with -DCTL_FUZZ=ON and clang, where the
# top-level CMakeLists instruments ctl_grammar and ctl_compiler. See smoke.sh.
if(NOT CTL_FUZZ)
  return()
endif()

add_executable(fuzz_parse fuzz_parse.cpp)
target_link_libraries(fuzz_parse PRIVATE ctl_compiler)
target_compile_options(fuzz_parse PRIVATE ${CTL_WARNINGS} ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
target_link_options(fuzz_parse PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)

# The table reader (table/table.cpp), seeded from tests/fuzz/table-corpus, table.dict.
add_executable(fuzz_table fuzz_table.cpp)
target_link_libraries(fuzz_table PRIVATE ctl_table)
target_compile_options(fuzz_table PRIVATE ${CTL_WARNINGS} ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
target_link_options(fuzz_table PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
