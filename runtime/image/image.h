// A rendered frame: linear RGB floats, rows from the top of the picture down.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

namespace ctl::runtime {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // 3 * width * height: r, g, b of (0,0), (1,0), ...
};

inline Image makeImage(int width, int height) {
  return Image{width, height, std::vector<float>(3 * static_cast<std::size_t>(width) * height)};
}

inline std::size_t pixelIndex(const Image& image, int x, int y) {
  return 3 * (static_cast<std::size_t>(y) * image.width + x);
}

inline glm::vec3 pixelAt(const Image& image, int x, int y) {
  const std::size_t i = pixelIndex(image, x, y);
  return {image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]};
}

}  // namespace ctl::runtime
