# ctl: one file per command.
add_executable(ctl
  catalogue_command.cpp
  check_command.cpp
  command.cpp
  compile_command.cpp
  export_command.cpp
  farm_command.cpp
  fmt_command.cpp
  info_command.cpp
  live_session.cpp
  lsp_command.cpp
  main.cpp
  manual.cpp
  pencil_command.cpp
  plan_command.cpp
  plot_command.cpp
  preview_command.cpp
  render_command.cpp
  status_command.cpp
  storyboard_command.cpp
  video_command.cpp
  watch_command.cpp)
target_link_libraries(ctl PRIVATE ctl_compiler ctl_runtime ctl_live ctl_lsp CLI11::CLI11)
target_compile_options(ctl PRIVATE ${CTL_WARNINGS})
target_compile_definitions(ctl PRIVATE CTL_VERSION="${PROJECT_VERSION}")

# `cmake --install build --prefix P`: P/bin/ctl, which finds its stdlib in P/share/ctl/stdlib
# (compiler/sema/check.cpp stdlibRoot), the man page and the bash completion.
install(TARGETS ctl RUNTIME DESTINATION bin)
# OpenImageIO's codec, loaded on first use (runtime/image/codec.h) from PREFIX/lib/ctl/.
install(TARGETS ctl_codec_oiio LIBRARY DESTINATION lib/ctl)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/stdlib/ DESTINATION share/ctl/stdlib)
install(FILES ${CMAKE_SOURCE_DIR}/docs/ctl.1 DESTINATION share/man/man1)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/ctl.bash
  COMMAND sh -c "'$<TARGET_FILE:ctl>' help --bash-completion > '${CMAKE_CURRENT_BINARY_DIR}/ctl.bash'"
  DEPENDS ctl VERBATIM)
add_custom_target(ctl_bash_completion ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/ctl.bash)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ctl.bash DESTINATION share/bash-completion/completions
        RENAME ctl)
