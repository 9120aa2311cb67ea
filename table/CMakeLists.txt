# The animation table: the one seam between the compiler and the runtime.
ctl_library(ctl_table
  SOURCES
    frame_list.cpp
    rotation.cpp
    table.cpp
  PUBLIC ctl_base fmt::fmt glm::glm)

ctl_test(ctl_table_test
  SOURCES
    frame_list_test.cpp
    rotation_test.cpp
    table_test.cpp
  LINKS ctl_table)
