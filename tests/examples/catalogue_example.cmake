# Runs `ctl catalogue` on scripts at a tiny size and checks that the sheet is written
# (tests/examples/CMakeLists.txt).
#   cmake -DCTL=ctl "-DFILES=a.ctl;b.ctl" -DOUT=dir/x.png -DWIDTH=48 -P catalogue_example.cmake
file(REMOVE ${OUT})
execute_process(COMMAND ${CTL} catalogue ${FILES} --poses --width ${WIDTH} --samples 1 -o ${OUT}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ctl catalogue ${FILES} failed (${rc})")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "ctl catalogue: ${OUT} was not written")
endif()
