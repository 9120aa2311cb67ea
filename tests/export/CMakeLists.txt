# ctl export, checked by the programs that read its files (docs/export.md): POV-Ray renders
# the exported frame like `ctl render`, Blender imports the glTF with its motion, and
# every example exports to every format without an error.
find_program(POVRAY_PROGRAM povray)
find_program(BLENDER_PROGRAM blender)

ctl_test(ctl_export_programs_test
  SOURCES
    blender_import_test.cpp
    pov_render_test.cpp
  LINKS ctl_runtime)
add_dependencies(ctl_export_programs_test ctl)
target_compile_definitions(ctl_export_programs_test PRIVATE
  CTL_BINARY="$<TARGET_FILE:ctl>"
  CTL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CTL_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  POVRAY_PROGRAM="${POVRAY_PROGRAM}"
  BLENDER_PROGRAM="${BLENDER_PROGRAM}")

# Every example (with a scene) exports to every format, with no error: compiled once,
# its table exported four times.
file(GLOB_RECURSE _examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.ctl)
foreach(ex ${_examples})
  file(READ ${ex} _text)
  if(NOT _text MATCHES "(^|\n)scene ")
    continue()
  endif()
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/examples ${ex})
  string(REGEX REPLACE "\\.ctl$" "" name "${rel}")
  string(REPLACE "/" "_" name "${name}")
  add_test(NAME example_export_${name}
           COMMAND ${CMAKE_COMMAND} -DCTL=$<TARGET_FILE:ctl> -DFILE=${ex}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/examples/${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/export_example.cmake)
endforeach()
