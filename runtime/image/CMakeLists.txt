# Pictures: the image type, reading and writing image files, rasterising, text, contact sheets.
# OpenImageIO is in a module of its own, loaded the first time an image other than a PNG is
# read or written (codec.h): a program that never touches one does not load its 260
# libraries. PNG goes through libpng, linked directly (png_codec.h).
add_library(ctl_codec_oiio MODULE codec_oiio.cpp memory_file.cpp)
target_include_directories(ctl_codec_oiio PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(ctl_codec_oiio PRIVATE OpenImageIO::OpenImageIO fmt::fmt)
target_compile_options(ctl_codec_oiio PRIVATE ${CTL_WARNINGS})
set_target_properties(ctl_codec_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN ON)

ctl_library(ctl_image
  SOURCES
    bitmap_font.cpp
    codec.cpp
    contact_sheet.cpp
    frame_pattern.cpp
    image_io.cpp
    png_codec.cpp
    raster.cpp
    srgb_byte.cpp
  PUBLIC ctl_base fmt::fmt
  PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
target_compile_definitions(ctl_image PRIVATE CTL_CODEC_PATH="$<TARGET_FILE:ctl_codec_oiio>")
add_dependencies(ctl_image ctl_codec_oiio)

ctl_test(ctl_image_test
  SOURCES
    contact_sheet_test.cpp
    frame_pattern_test.cpp
    image_io_test.cpp
    srgb_byte_test.cpp
    memory_file.cpp
    png_codec_test.cpp
    raster_test.cpp
  LINKS ctl_image OpenImageIO::OpenImageIO PNG::PNG)
