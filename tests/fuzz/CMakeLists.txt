# libFuzzer target over the front end; only with -DCTL_FUZZ=ON and clang, where the
# top-level CMakeLists instruments ctl_grammar and ctl_compiler. See smoke.sh.
if(NOT CTL_FUZZ)
  return()
endif()

add_executable(fuzz_parse fuzz_parse.cpp)
target_link_libraries(fuzz_parse PRIVATE ctl_compiler)
target_compile_options(fuzz_parse PRIVATE ${CTL_WARNINGS} ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
target_link_options(fuzz_parse PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)

# The table reader, the Appendix A model reader, the frame-list parser, the
# output-pattern parser and the PNG reader, each seeded from tests/fuzz/corpus_NAME with
# NAME.dict.
add_executable(fuzz_table fuzz_table.cpp)
target_link_libraries(fuzz_table PRIVATE ctl_table)
add_executable(fuzz_model fuzz_model.cpp)
target_link_libraries(fuzz_model PRIVATE ctl_compiler)
add_executable(fuzz_frame_list fuzz_frame_list.cpp)
target_link_libraries(fuzz_frame_list PRIVATE ctl_table)
add_executable(fuzz_frame_pattern fuzz_frame_pattern.cpp)
target_link_libraries(fuzz_frame_pattern PRIVATE ctl_image)
add_executable(fuzz_png fuzz_png.cpp)
target_link_libraries(fuzz_png PRIVATE ctl_image)
foreach(t fuzz_table fuzz_model fuzz_frame_list fuzz_frame_pattern fuzz_png)
  target_compile_options(${t} PRIVATE ${CTL_WARNINGS} ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE ${CTL_FUZZ_SANITIZE} -fsanitize=fuzzer)
endforeach()
