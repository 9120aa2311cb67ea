// distinct_colours MIN FILE…: prints how many distinct 8-bit sRGB colours each image has
// and exits 1 when any has fewer than MIN. The examples' render test uses it to catch a
// frame that shows nothing (a flat grey wall, a black frame) rather than its subject.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unordered_set>

#include "runtime/image/image_io.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: distinct_colours MIN FILE...\n");
    return 2;
  }
  const long min = std::strtol(argv[1], nullptr, 10);
  int status = 0;
  for (int i = 2; i < argc; ++i) {
    std::string error;
    auto image = ctl::runtime::readImage(argv[i], &error);
    if (!image) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 2;
    }
    const auto bytes = ctl::runtime::toSrgb8(*image);
    std::unordered_set<std::uint32_t> colours;
    for (std::size_t p = 0; p + 2 < bytes.size(); p += 3)
      colours.insert(std::uint32_t{bytes[p]} << 16 | std::uint32_t{bytes[p + 1]} << 8 |
                     bytes[p + 2]);
    const bool few = static_cast<long>(colours.size()) < min;
    std::printf("%s: %zu distinct colours%s\n", argv[i], colours.size(),
                few ? " (near-uniform: the subject is not in view)" : "");
    if (few) status = 1;
  }
  return status;
}
