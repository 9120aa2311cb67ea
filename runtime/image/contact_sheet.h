// The storyboard (SPEC §9, thesis §4.6, Fig 4.11): a contact sheet of a range of
// rendered frames in rows, each labelled with its frame number, so a discrepancy (a cast
// member missing from one frame) can be found by eye. A frame whose file is missing gets
// a crossed-out tile that says so.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/image/image.h"
#include "runtime/image/raster.h"

namespace ctl::runtime {

struct SheetFrame {
  int frame = 0;
  std::optional<Image> image;  // nullopt: the file is missing
  std::string label;           // under the tile; empty: the frame number
};

struct SheetSettings {
  int columns = 5;
  int tileWidth = 0;  // each frame is scaled to this width; 0: the first frame's own
  int gap = 8;        // pixels between tiles and round the edge
  std::string title;  // a line above the tiles; empty: none
};

// Where the tiles are, for tests.
struct SheetLayout {
  int tileWidth = 0, tileHeight = 0;
  int labelHeight = 0;                 // the strip under each tile holding its label
  std::vector<glm::ivec2> tileOrigin;  // top-left corner of each frame's picture
};

// Box-filtered (down) or nearest-neighbour (up) resampling.
Image resizeImage(const Image& image, int width, int height);

Image contactSheet(const std::vector<SheetFrame>& frames, const SheetSettings& settings,
                   SheetLayout* layout = nullptr);

}  // namespace ctl::runtime
