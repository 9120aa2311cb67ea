# Meaning: the loader, every statement form, name resolution, Appendix A and model files.
ctl_library(ctl_sema
  SOURCES
    appendix_a.cpp
    args.cpp
    check.cpp
    csg_names.cpp
    forms/dispatch.cpp
    forms/keys.cpp
    forms/model.cpp
    forms/objects.cpp
    forms/paths.cpp
    forms/scene.cpp
    forms/world.cpp
    model_import.cpp
    resolve.cpp
    script_path.cpp
    stdlib_index.cpp
  PUBLIC ctl_syntax ctl_motion ctl_base glm::glm fmt::fmt)

ctl_test(ctl_sema_test
  SOURCES
    appendix_a_test.cpp
    docs_test.cpp
    forms/scene_test.cpp
    forms/world_test.cpp
  LINKS ctl_sema)
