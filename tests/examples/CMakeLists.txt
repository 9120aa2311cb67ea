# End to end: every example checks clean, and an example whose opening comment
# says `// Run: ctl compile …` also compiles to a table (read back and written
# again byte for byte: see table/table_test.cpp). Every `// Run: ctl plot …` line
# is run too, from the source tree (its paths are relative to it), with its `-o`
# picture written into this build folder. Examples in subfolders
# (examples/hit-the-show/) are included; their test names carry the folder.
file(GLOB_RECURSE _examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.ctl)
foreach(ex ${_examples})
  file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR}/examples ${ex})
  string(REGEX REPLACE "\\.ctl$" "" name "${rel}")
  string(REPLACE "/" "_" name "${name}")
  add_test(NAME example_check_${name} COMMAND ctl check --Werror ${ex})
  file(READ ${ex} _text)
  if(_text MATCHES "// Run: ctl compile")
    add_test(NAME example_compile_${name} COMMAND ctl compile ${ex} -o ${CMAKE_CURRENT_BINARY_DIR}/${name}.table)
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
endforeach()

# Each figure example shows what its opening comment claims, asserted on the planned
# table (tests/examples/figures_test.cpp).
add_executable(figures_test ${CMAKE_CURRENT_SOURCE_DIR}/figures_test.cpp)
target_link_libraries(figures_test PRIVATE ctl_compiler GTest::gtest_main)
target_compile_options(figures_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(figures_test PRIVATE CTL_EXAMPLES="${CMAKE_SOURCE_DIR}/examples")
gtest_discover_tests(figures_test DISCOVERY_TIMEOUT 60)
