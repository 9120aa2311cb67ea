# Planning: the program planned frame by frame into the animation table.
ctl_library(ctl_plan
  SOURCES
    catalogue_entries.cpp
    collisions.cpp
    effects_plan.cpp
    heading_keys.cpp
    keyframes.cpp
    plan.cpp
    provenance.cpp
    scene_export.cpp
    track_def.cpp
  PUBLIC ctl_sema ctl_table)

ctl_test(ctl_plan_test
  SOURCES
    catalogue_entries_test.cpp
    collisions_test.cpp
    imported_models_test.cpp
    plan_test.cpp
  LINKS ctl_plan)
