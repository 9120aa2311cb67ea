# What tests and benches share, never linked by ctl itself: scratch file systems for the
# write-failure tests, a runner for the built ctl and a test's own folder (ctl_test_support,
# on base and GTest alone), and the script → table fixture (ctl_test_scripts, which links
# the compiler).
ctl_library(ctl_test_support
  SOURCES
    ctl_run.cpp
    scratch_mount.cpp
    test_folder.cpp
  PUBLIC ctl_base GTest::gtest fmt::fmt)

ctl_library(ctl_test_scripts
  SOURCES compiled_script.cpp
  PUBLIC ctl_compiler ctl_base GTest::gtest)
