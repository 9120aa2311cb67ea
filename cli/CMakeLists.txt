# ctl: one file per command.
add_executable(ctl
  catalogue_command.cpp
  check_command.cpp
  command.cpp
  compile_command.cpp
  farm_command.cpp
  fmt_command.cpp
  frame_range.cpp
  info_command.cpp
  main.cpp
  pencil_command.cpp
  plan_command.cpp
  plot_command.cpp
  render_command.cpp
  status_command.cpp
  storyboard_command.cpp
  video_command.cpp)
target_link_libraries(ctl PRIVATE ctl_compiler ctl_runtime CLI11::CLI11)
target_compile_options(ctl PRIVATE ${CTL_WARNINGS})
target_compile_definitions(ctl PRIVATE CTL_VERSION="${PROJECT_VERSION}")
