# `ctl render` end to end: the built binary on tests/render/*.ctl, its frames compared
# byte for byte (script against table, thread counts, shards, interrupted and edited runs).
add_executable(render_cli_test render_cli_test.cpp)
target_link_libraries(render_cli_test PRIVATE ctl_runtime ctl_test_support GTest::gtest_main fmt::fmt
  nlohmann_json::nlohmann_json)
target_compile_options(render_cli_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(render_cli_test PRIVATE
  CTL_RENDER_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(render_cli_test ctl)
# COST: a case takes ~5 s in CI (several renders each), more than most: start them early.
gtest_discover_tests(render_cli_test DISCOVERY_TIMEOUT 60 PROPERTIES COST 5)
