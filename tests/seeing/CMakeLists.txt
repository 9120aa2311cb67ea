# End to end: the commands that show the work (docs/seeing.md) — plan, storyboard, video,
# pencil, wire-frame render — run on the examples and on frames made with oiiotool; seeing.sh has the cases.
find_program(CTL_OIIOTOOL oiiotool)
set(_cases plan plan_usage storyboard video_gif video_mp4_without_ffmpeg pencil
    pencil_usage render_wire plan_underlay)
foreach(c ${_cases})
  add_test(NAME seeing_${c}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/seeing.sh ${c} $<TARGET_FILE:ctl>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${c} "${CTL_OIIOTOOL}")
  set_tests_properties(seeing_${c} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
