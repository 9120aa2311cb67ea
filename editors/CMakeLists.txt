# editors/: highlighting and setup for VS Code, Vim/Neovim and Emacs (docs/editors.md).
# The test checks their keyword lists against the compiler's forms, and that Vim's
# filetype detection claims Controller scripts and not colour transforms.
ctl_test(ctl_editors_test
  SOURCES
    keywords_test.cpp
    vim_filetype_test.cpp
  LINKS ctl_sema nlohmann_json::nlohmann_json)
target_compile_definitions(ctl_editors_test PRIVATE CTL_SOURCE_ROOT="${CMAKE_SOURCE_DIR}")
