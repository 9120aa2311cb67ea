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
  # COST: about its seconds in CI (five `ctl` runs, CGAL meshing the CSG), so that on a fresh
  # build the slow ones start first; the CSG-heavy scenes take two to three times as long.
  set(_cost 6)
  if(name MATCHES "^(fig5_5_fall|hit-the-show_alien|procession)$")
    set(_cost 14)
  endif()
  set_tests_properties(example_export_${name} PROPERTIES COST ${_cost})
endforeach()

# Bad arguments are usage errors (exit 2) with a clear message, and nothing is written.
set(_room ${CMAKE_SOURCE_DIR}/examples/hit-the-show/room.ctl)
add_test(NAME export_refuses_an_unknown_format
         COMMAND ctl export ${_room} --format obj -o ${CMAKE_CURRENT_BINARY_DIR}/bad/room.obj)
set_tests_properties(export_refuses_an_unknown_format PROPERTIES
                     PASS_REGULAR_EXPRESSION "error: --format: unknown format 'obj' \\(gltf, glb, usda or pov\\)")
add_test(NAME export_refuses_an_extension_naming_no_format
         COMMAND ctl export ${_room} -o ${CMAKE_CURRENT_BINARY_DIR}/bad/room.txt)
set_tests_properties(export_refuses_an_extension_naming_no_format PROPERTIES
                     PASS_REGULAR_EXPRESSION "the extension names no format")
add_test(NAME export_refuses_frames_outside_the_scene
         COMMAND ctl export ${_room} --frames 200-300 -o ${CMAKE_CURRENT_BINARY_DIR}/bad/room.pov)
set_tests_properties(export_refuses_frames_outside_the_scene PROPERTIES
                     PASS_REGULAR_EXPRESSION "--frames: 200-300 is outside the scene \\(frames 1..240\\)")
# --Werror: a warning (glTF cannot carry the edit list) is an error, and no file is written.
add_test(NAME export_werror_makes_a_lost_property_an_error
         COMMAND ${CMAKE_COMMAND} -E env sh -c
                 "'$<TARGET_FILE:ctl>' export '${_room}' --Werror -o '${CMAKE_CURRENT_BINARY_DIR}/werror/room.glb' 2>&1 | grep -q 'ctl export: error: wide: shot:' && test ! -e '${CMAKE_CURRENT_BINARY_DIR}/werror/room.glb'")
