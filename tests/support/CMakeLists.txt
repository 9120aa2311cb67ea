# What tests and benches share, never linked by ctl itself: a scratch file system for the
# write-failure tests (links only base), and the script → table fixture (links the compiler).
ctl_library(ctl_test_mounts
  SOURCES scratch_mount.cpp
  PUBLIC ctl_base)

ctl_library(ctl_test_scripts
  SOURCES compiled_script.cpp
  PUBLIC ctl_compiler ctl_base)
