# Pictures: the image type, reading and writing image files, rasterising, text, contact sheets.
ctl_library(ctl_image
  SOURCES
    bitmap_font.cpp
    contact_sheet.cpp
    frame_pattern.cpp
    image_io.cpp
    memory_file.cpp
    raster.cpp
  PUBLIC ctl_base fmt::fmt OpenImageIO::OpenImageIO)

ctl_test(ctl_image_test
  SOURCES
    contact_sheet_test.cpp
    frame_pattern_test.cpp
    image_io_test.cpp
    raster_test.cpp
  LINKS ctl_image)
