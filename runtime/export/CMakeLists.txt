# Export: the animation table's frames as glTF, USD and POV-Ray files (docs/export.md).
ctl_library(ctl_export
  SOURCES
    export.cpp
    export_scene.cpp
    pov_export.cpp
  PUBLIC ctl_trace)
