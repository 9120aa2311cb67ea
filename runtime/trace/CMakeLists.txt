# The ray tracer: the scene built from the table, shapes, CSG span lists, Embree.
ctl_library(ctl_trace
  SOURCES
    camera.cpp
    csg.cpp
    frame_reuse.cpp
    frame_transform.cpp
    sampling.cpp
    scene_from_table.cpp
    shapes.cpp
    trace_resources.cpp
    tracer.cpp
  PUBLIC ctl_image ctl_table glm::glm embree TBB::tbb)

ctl_test(ctl_trace_test
  SOURCES
    camera_test.cpp
    csg_test.cpp
    sampling_test.cpp
    shapes_test.cpp
    tracer_test.cpp
  LINKS ctl_trace)
# GLM's matrix and vector operators always inlined in the tracer. GCC's inlining budget
# for tracer.cpp runs out where it will: a change elsewhere in the file (a shadow-ray
# path, since dropped) turned a ray's move into a primitive's unit space (mat4 × vec4,
# in every shape query) into a call, 10% of the pov_compare still (perf, issue 11). The
# same arithmetic either way: the pictures do not change.
target_compile_definitions(ctl_trace PRIVATE GLM_FORCE_INLINE)
