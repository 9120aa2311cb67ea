# ctl's inputs and outputs through the real binary: what -o can name (a device, a FIFO, a
# symlink, a directory), failures that must keep the previous file, planted temporaries,
# and inputs that are not regular files.
add_executable(safe_io_test safe_io_test.cpp)
target_link_libraries(safe_io_test PRIVATE ctl_test_support GTest::gtest_main fmt::fmt)
target_compile_options(safe_io_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(safe_io_test PRIVATE
  CTL_RENDER_DIR="${CMAKE_SOURCE_DIR}/tests/render" CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(safe_io_test ctl)
gtest_discover_tests(safe_io_test DISCOVERY_TIMEOUT 60)

# A corrupted or hand-edited table is refused by the commands that read one (issue 17).
add_executable(table_input_test table_input_test.cpp)
target_link_libraries(table_input_test PRIVATE ctl_test_support GTest::gtest_main fmt::fmt)
target_compile_options(table_input_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(table_input_test PRIVATE
  CTL_RENDER_DIR="${CMAKE_SOURCE_DIR}/tests/render" CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(table_input_test ctl)
gtest_discover_tests(table_input_test DISCOVERY_TIMEOUT 60)

# End to end: the command-line convention every command shares — help, the man page, bash
# completion, exit codes, standard input, --quiet/--verbose, colour, frame lists, output
# patterns, width limits; cli.sh has the cases. install.sh installs to a temporary prefix.
set(_cases help man completion exit_codes stdin verbosity color compile_output frames width
           outside_project adaptive image_codec)
foreach(c ${_cases})
  add_test(NAME cli_${c}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli.sh ${c} $<TARGET_FILE:ctl>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${c})
  set_tests_properties(cli_${c} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# COST: seconds a case took in CI, so that on a fresh build (no ctest timing data yet)
# the longest start first and the last to finish are short ones.
set_tests_properties(cli_help PROPERTIES COST 40)
set_tests_properties(cli_frames cli_exit_codes PROPERTIES COST 12)
set_tests_properties(cli_adaptive cli_outside_project cli_stdin cli_width PROPERTIES COST 6)
add_test(NAME cli_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install)
