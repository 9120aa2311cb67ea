# End to end: every example checks clean, and an example whose opening comment
# says `// Run: ctl compile …` also compiles to a table (read back and written
# again byte for byte: see table/table_test.cpp).
file(GLOB _examples CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.ctl)
foreach(ex ${_examples})
  get_filename_component(name ${ex} NAME_WE)
  add_test(NAME example_check_${name} COMMAND ctl check --Werror ${ex})
  file(READ ${ex} _text)
  if(_text MATCHES "// Run: ctl compile")
    add_test(NAME example_compile_${name} COMMAND ctl compile ${ex} -o ${CMAKE_CURRENT_BINARY_DIR}/${name}.table)
  endif()
endforeach()
