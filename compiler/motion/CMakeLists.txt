# Motion: the pure math of planning (curves, segments, fairing, mass, gravity, wind, stagger, …).
ctl_library(ctl_motion
  SOURCES
    anticipation.cpp
    bspline.cpp
    fairing.cpp
    gravity.cpp
    heading.cpp
    interpolation.cpp
    mass.cpp
    motion_segment.cpp
    squash.cpp
    stagger.cpp
    track.cpp
    wind.cpp
  PUBLIC glm::glm fmt::fmt)

ctl_test(ctl_motion_test
  SOURCES
    anticipation_test.cpp
    bspline_test.cpp
    fairing_test.cpp
    gravity_test.cpp
    heading_test.cpp
    interpolation_test.cpp
    mass_test.cpp
    motion_segment_test.cpp
    squash_test.cpp
    stagger_test.cpp
    track_test.cpp
    wind_test.cpp
  LINKS ctl_motion)
