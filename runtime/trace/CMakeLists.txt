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
