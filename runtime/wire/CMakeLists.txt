# Wire frames, the plan view, the pencil test and parameter plots.
ctl_library(ctl_wire
  SOURCES
    pencil.cpp
    plan_view.cpp
    plot.cpp
    wire.cpp
  PUBLIC ctl_trace)

ctl_test(ctl_wire_test
  SOURCES
    pencil_test.cpp
    plan_view_test.cpp
    plot_test.cpp
    wire_test.cpp
  LINKS ctl_wire)
