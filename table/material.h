// The optical definition of a solid (Appendix A's MATERIAL block, the script's
// `material`): what the compiler writes in the table's `material` lines and the runtime
// shades with.
#pragma once

#include <string>

#include "table/vec3.h"

namespace ctl::table {

struct Material {
  std::string name;
  Vec3 colour{1, 1, 1};     // COLOR; also tints mirror reflection and transmission
  double surface = 1;       // SURFACE: diffuse (and ambient) coefficient
  double reflection = 0;    // REFLECTION: specular (Phong highlight) coefficient
  double mirror = 0;        // MIRROR: weight of the mirror-reflected ray
  double translucency = 0;  // TRANSLUCENCY: weight of the refracted ray
  double attenRate = 0;     // ATTEN_RATE: light inside decays by exp(-rate * distance)
  double refraction = 1;    // REFRACTION: index
  std::string texture;      // image file (any format OpenImageIO reads); empty: none
  bool operator==(const Material&) const = default;
};

}  // namespace ctl::table
