# Frame output: render jobs (frame lists, shards), the manifest log, the farm's job scripts,
# video, the catalogue.
ctl_library(ctl_output
  SOURCES
    catalogue.cpp
    farm_script.cpp
    manifest.cpp
    output_place.cpp
    render_job.cpp
    runtime.cpp
    video.cpp
  PUBLIC ctl_wire TBB::tbb
  PRIVATE PkgConfig::XXHASH)

ctl_test(ctl_output_test
  SOURCES
    farm_script_test.cpp
    manifest_test.cpp
    output_place_test.cpp
    video_test.cpp
  LINKS ctl_output ctl_test_support OpenImageIO::OpenImageIO)
