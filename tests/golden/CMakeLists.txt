# Golden script tests: each tests/golden/<command>/NAME.ctl is run as
# `ctl <command> NAME.ctl` from tests/golden/<command>, and its output and exit
# code are compared with NAME.expected. To refresh after an intended change:
#   CTL_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden
# then review the diff with git.
add_executable(golden_test golden_test.cpp)
target_link_libraries(golden_test PRIVATE GTest::gtest_main fmt::fmt)
target_compile_options(golden_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(golden_test PRIVATE
  CTL_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(golden_test ctl)
# The cases are listed when golden_test is linked: relink it when a command
# folder changes (a script added or removed), so `cmake --build` lists a new NAME.ctl.
file(GLOB _golden_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${_golden_dirs})
  if(IS_DIRECTORY ${d})
    set_property(TARGET golden_test APPEND PROPERTY LINK_DEPENDS ${d})
  endif()
endforeach()
gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 60)
# Cases are listed when the test binary is discovered: rebuild it when a case is
# added or removed, so a new script is never silently skipped.
file(GLOB _golden_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.ctl)
set_property(SOURCE golden_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${_golden_cases})
