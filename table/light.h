// A light's type (§4.5, Appendix A): a point, an infinitely distant light or a spot.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "table/names.h"

namespace ctl::table {

enum class LightType { Point, Infinite, Spot };

inline constexpr NameList<LightType, 3> kLightTypeNames{{
    {LightType::Point, "point"},
    {LightType::Infinite, "infinite"},
    {LightType::Spot, "spot"},
}};

constexpr std::string_view lightTypeName(LightType t) {
  return nameIn(kLightTypeNames, t);
}
constexpr std::optional<LightType> lightTypeNamed(std::string_view w) {
  return valueIn(kLightTypeNames, w);
}
// The words, in order: for a parser's "one of" and its did-you-mean.
inline std::vector<std::string> lightTypeWords() {
  std::vector<std::string> out;
  for (const auto& [t, w] : kLightTypeNames) out.emplace_back(w);
  return out;
}

}  // namespace ctl::table
