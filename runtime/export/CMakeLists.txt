# Export: the animation table's frames as glTF, USD and POV-Ray files (docs/export.md).
find_package(CGAL REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
ctl_library(ctl_export
  SOURCES
    export.cpp
    export_scene.cpp
    gltf_export.cpp
    mesh.cpp
    pov_export.cpp
    solid_mesh.cpp
    usda_export.cpp
  PUBLIC ctl_trace
  PRIVATE CGAL::CGAL TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
# CGAL's headers are not -Wextra clean.
set_source_files_properties(solid_mesh.cpp PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")

ctl_test(ctl_export_test
  SOURCES
    gltf_export_test.cpp
    mesh_test.cpp
    usda_export_test.cpp
  LINKS ctl_export TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
