# End to end: every example checks clean, and an example whose opening comment
# says `// Run: ctl compile …` also compiles to a table without a warning (read back and written
# again byte for byte: see table/table_test.cpp). Every `// Run: ctl plot …` line
# is run too, from the source tree (its paths are relative to it), with its `-o`
# picture written into this build folder. Examples in subfolders
# (examples/hit-the-show/) are included; their test names carry the folder.
# distinct_colours: how many colours a rendered frame has (render_example.cmake).
add_executable(distinct_colours distinct_colours.cpp)
target_link_libraries(distinct_colours PRIVATE ctl_image)
target_compile_options(distinct_colours PRIVATE ${CTL_WARNINGS})

file(GLOB_RECURSE _examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.ctl)
foreach(ex ${_examples})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/examples ${ex})
  string(REGEX REPLACE "\\.ctl$" "" name "${rel}")
  string(REPLACE "/" "_" name "${name}")
  add_test(NAME example_check_${name} COMMAND ctl check --Werror ${ex})
  file(READ ${ex} _text)
  if(_text MATCHES "// Run: ctl compile")
    add_test(NAME example_compile_${name} COMMAND ctl compile --Werror ${ex} -o ${CMAKE_CURRENT_BINARY_DIR}/${name}.table)
  endif()
  file(STRINGS ${ex} _plots REGEX "^// Run: ctl plot ")
  set(_i 0)
  foreach(line ${_plots})
    string(REGEX REPLACE "^// Run: ctl plot " "" args "${line}")
    separate_arguments(args UNIX_COMMAND "${args}")
    # The picture goes into the build folder, never into the source tree.
    list(FIND args "-o" _o)
    if(_o GREATER -1)
      math(EXPR _v "${_o} + 1")
      list(GET args ${_v} _out)
      get_filename_component(_out ${_out} NAME)
      list(REMOVE_AT args ${_v})
      list(INSERT args ${_v} ${CMAKE_CURRENT_BINARY_DIR}/plots/${_out})
    else()
      list(APPEND args -o ${CMAKE_CURRENT_BINARY_DIR}/plots/${name}_${_i}.svg)
    endif()
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/plots)
    add_test(NAME example_plot_${name}_${_i} COMMAND ctl plot ${args}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    math(EXPR _i "${_i} + 1")
  endforeach()
  # Every scene renders: its first, middle and last frames at a tiny size, and its first and
  # middle frames show something (at least 16 distinct colours: not a flat wall). The range is
  # read from the scene statement here (one `ctl` start fewer), else from `ctl info`.
  if(_text MATCHES "(^|\n)scene [^\n]*start ([0-9]+); end ([0-9]+)")
    set(_range -DFIRST=${CMAKE_MATCH_2} -DLAST=${CMAKE_MATCH_3})
  else()
    set(_range)
  endif()
  if(_text MATCHES "(^|\n)scene ")
    add_test(NAME example_render_${name}
             COMMAND ${CMAKE_COMMAND} -DCTL=$<TARGET_FILE:ctl> -DFILE=${ex} ${_range}
                     -DCOLOURS=$<TARGET_FILE:distinct_colours>
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/frames/${name} -DWIDTH=64
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render_example.cmake)
  endif()
endforeach()

# Every stdlib file checks, and the sets and cast of each show in `ctl catalogue` (every
# pose) at a tiny size; a file of materials alone is refused with a clear error. One `ctl`
# run each for all the files: starting `ctl` costs more than a tiny catalogue.
file(GLOB_RECURSE _stdlib CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/stdlib/*.ctl)
set(_shown)
foreach(lib ${_stdlib})
  file(READ ${lib} _text)
  if(_text MATCHES "(^|\n)(model|set|cast) ")
    list(APPEND _shown ${lib})
  else()
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/stdlib ${lib})
    string(REGEX REPLACE "\\.ctl$" "" name "${rel}")
    string(REPLACE "/" "_" name "${name}")
    add_test(NAME stdlib_catalogue_refuses_${name}
             COMMAND ctl catalogue ${lib} -o ${CMAKE_CURRENT_BINARY_DIR}/catalogue/${name}.png)
    set_tests_properties(stdlib_catalogue_refuses_${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "defines no sets or cast members")
  endif()
endforeach()
add_test(NAME stdlib_check COMMAND ctl check --Werror ${_stdlib})
add_test(NAME stdlib_catalogue
         COMMAND ${CMAKE_COMMAND} -DCTL=$<TARGET_FILE:ctl> "-DFILES=${_shown}"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/catalogue/stdlib.png -DWIDTH=48
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/catalogue_example.cmake)

# The README's tour, line by line, as a newcomer types it.
add_test(NAME readme_tour
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/readme_tour.sh $<TARGET_FILE:ctl>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_tour)

# The planned table of every example is the one its text reads back as; each figure
# example shows the behaviour its opening comment claims; adding an object changes only
# its own lines of the table.
ctl_test(ctl_examples_test
  SOURCES canonical_table_test.cpp figures_test.cpp object_identity_test.cpp
  LINKS ctl_plan ctl_test_scripts)
target_compile_definitions(ctl_examples_test PRIVATE CTL_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
