# The compiler: script → animation table, in four layers.
add_subdirectory(syntax)
add_subdirectory(motion)
add_subdirectory(sema)
add_subdirectory(plan)
target_compile_definitions(ctl_sema PRIVATE CTL_SOURCE_STDLIB="${CMAKE_SOURCE_DIR}/stdlib")
# The whole compiler, for its users (cli, tests, benches).
add_library(ctl_compiler INTERFACE)
target_link_libraries(ctl_compiler INTERFACE ctl_plan)
