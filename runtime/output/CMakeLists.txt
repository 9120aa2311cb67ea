# Frame output: render jobs (frame lists, shards, manifest), video, the catalogue.
ctl_library(ctl_output
  SOURCES
    catalogue.cpp
    manifest.cpp
    render_job.cpp
    runtime.cpp
    video.cpp
  PUBLIC ctl_wire TBB::tbb
  PRIVATE PkgConfig::XXHASH)

ctl_test(ctl_output_test
  SOURCES
    manifest_test.cpp
    video_test.cpp
  LINKS ctl_output)
