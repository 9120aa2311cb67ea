// What an object of a scene is (§4.5): a camera, a cast member or a light. The table's
// `object` lines and the script's statements use these words.
#pragma once

#include <optional>
#include <string_view>

#include "table/names.h"

namespace ctl::table {

enum class ObjectKind { Camera, Cast, Light };

inline constexpr NameList<ObjectKind, 3> kObjectKindNames{{
    {ObjectKind::Camera, "camera"},
    {ObjectKind::Cast, "cast"},
    {ObjectKind::Light, "light"},
}};

constexpr std::string_view kindName(ObjectKind k) {
  return nameIn(kObjectKindNames, k);
}
constexpr std::optional<ObjectKind> kindNamed(std::string_view w) {
  return valueIn(kObjectKindNames, w);
}
// The noun for prose (diagnostics, legends): "camera", "cast member", "light".
constexpr std::string_view kindNoun(ObjectKind k) {
  return k == ObjectKind::Cast ? "cast member" : kindName(k);
}

}  // namespace ctl::table
