# live/: the edit → see loop of `ctl watch` and `ctl preview` (docs/seeing.md): inotify,
# the rebuild that re-renders only changed frames, and the preview's HTTP server and page.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(CTL_PAGE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/page/index.html
    ${CMAKE_CURRENT_SOURCE_DIR}/page/app.js ${CMAKE_CURRENT_SOURCE_DIR}/page/style.css)
set(CTL_PAGE_HEADER ${CMAKE_BINARY_DIR}/generated/live/page_files.h)
add_custom_command(
  OUTPUT ${CTL_PAGE_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${CTL_PAGE_HEADER} -DPAGE=${CMAKE_CURRENT_SOURCE_DIR}/page
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${CTL_PAGE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the preview page (live/page/)")

ctl_library(ctl_live
  SOURCES
    file_watch.cpp
    live_build.cpp
    preview_server.cpp
    request_path.cpp
    ${CTL_PAGE_HEADER}
  PUBLIC ctl_compiler ctl_runtime
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
target_include_directories(ctl_live PRIVATE ${CMAKE_BINARY_DIR}/generated)

ctl_test(ctl_live_test
  SOURCES
    file_watch_test.cpp
    live_build_test.cpp
    request_path_test.cpp
  LINKS ctl_live ctl_test_support)

# The preview in a real browser (headless Chromium over the DevTools pipe; skipped, exit 77,
# without Chromium). CTL_UPDATE_SCREENSHOT=1 writes its screenshot to docs/images/.
find_program(NODE_PROGRAM node)
if(NODE_PROGRAM)
  add_test(NAME PreviewInChromium
           COMMAND ${NODE_PROGRAM} ${CMAKE_CURRENT_SOURCE_DIR}/preview_browser_test.mjs
                   $<TARGET_FILE:ctl> ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/browser
                   ${CMAKE_SOURCE_DIR}/docs/images/preview.png)
  set_tests_properties(PreviewInChromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
