# The bottom layer: what every other layer needs and would otherwise write again — reading
# an input file, writing an output file atomically, parsing an integer, UTF-8.
ctl_library(ctl_base
  SOURCES
    allocator.cpp
    atomic_write.cpp
    file_read.cpp
    integer.cpp
    utf8.cpp
  PUBLIC fmt::fmt ctl_allocator)

ctl_test(ctl_base_test
  SOURCES
    atomic_write_test.cpp
    file_read_test.cpp
    integer_test.cpp
    utf8_test.cpp
  LINKS ctl_base ctl_test_support)
