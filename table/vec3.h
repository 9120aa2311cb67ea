// The table's vector: x, y, z (or r, g, b), in set units, degrees or linear colour.
#pragma once

#include <array>

namespace ctl::table {

using Vec3 = std::array<double, 3>;

}  // namespace ctl::table
