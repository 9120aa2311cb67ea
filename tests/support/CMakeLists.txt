# What tests and benches share, never linked by ctl itself: scratch file systems for the
# write-failure tests and a runner for the built ctl (ctl_test_support, on base alone), and
# the script → table fixture (ctl_test_scripts, which links the compiler).
ctl_library(ctl_test_support
  SOURCES
    ctl_run.cpp
    scratch_mount.cpp
  PUBLIC ctl_base)

ctl_library(ctl_test_scripts
  SOURCES compiled_script.cpp
  PUBLIC ctl_compiler ctl_base GTest::gtest)
