# The runtime: animation table → frames. It links no compiler library.
add_subdirectory(image)
add_subdirectory(trace)
add_subdirectory(wire)
add_subdirectory(output)
add_subdirectory(export)
# The whole runtime, for its users (cli, tests, benches).
add_library(ctl_runtime INTERFACE)
target_link_libraries(ctl_runtime INTERFACE ctl_output ctl_export)

# Runtime tests that start from a compiled script: they link the compiler too, so they are a
# binary of their own (the runtime's own test binaries above link no compiler library).
ctl_test(ctl_runtime_pipeline_test
  SOURCES
    trace/frame_reuse_test.cpp
    trace/scene_from_table_test.cpp
    output/render_job_test.cpp
    output/catalogue_test.cpp
  LINKS ctl_runtime ctl_test_scripts)
