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
