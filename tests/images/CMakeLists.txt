# Reference images (tests/images/README.md): each tests/images/scenes/NAME.ctl is rendered
# by the real `ctl render` and compared, within a tolerance, with reference/NAME.png. The
# frames rendered, and on a mismatch a diff image, are left in this folder's build folder.
# To refresh after an intended change to the pictures:
#   CTL_UPDATE_REFERENCES=1 ctest --test-dir build -R ImageReference
# then look at every changed reference before committing.
add_executable(image_reference_test image_reference_test.cpp)
target_link_libraries(image_reference_test PRIVATE ctl_runtime GTest::gtest_main fmt::fmt)
target_compile_options(image_reference_test PRIVATE ${CTL_WARNINGS})
target_compile_definitions(image_reference_test PRIVATE
  CTL_IMAGES_DIR="${CMAKE_CURRENT_SOURCE_DIR}" CTL_IMAGES_OUT="${CMAKE_CURRENT_BINARY_DIR}/actual"
  CTL_BINARY="$<TARGET_FILE:ctl>")
add_dependencies(image_reference_test ctl)
gtest_discover_tests(image_reference_test DISCOVERY_TIMEOUT 60)
# Cases are listed when the test binary is discovered: rebuild it when a scene is added
# or removed, so a new script is never silently skipped.
file(GLOB _image_scenes CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.ctl)
set_property(SOURCE image_reference_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${_image_scenes})
