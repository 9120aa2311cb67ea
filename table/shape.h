// A primitive: one of the unit shapes of SPEC §12 / Appendix A, scaled, turned and moved
// into its model's space. The unit sizes are in runtime/trace/scene.h (cube edge 1,
// sphere radius 1, …); the words are the script's, the table's and Appendix A's.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "table/names.h"
#include "table/vec3.h"

namespace ctl::table {

enum class Shape { Cone, Cube, Cylinder, Ellipsoid, Plane, Sphere, Torus };

inline constexpr NameList<Shape, 7> kShapeNames{{
    {Shape::Cone, "cone"},
    {Shape::Cube, "cube"},
    {Shape::Cylinder, "cylinder"},
    {Shape::Ellipsoid, "ellipsoid"},
    {Shape::Plane, "plane"},
    {Shape::Sphere, "sphere"},
    {Shape::Torus, "torus"},
}};

constexpr std::string_view shapeName(Shape s) {
  return nameIn(kShapeNames, s);
}
constexpr std::optional<Shape> shapeNamed(std::string_view w) {
  return valueIn(kShapeNames, w);
}
// The words, in order: for a parser's "one of" and its did-you-mean.
inline std::vector<std::string> shapeWords() {
  std::vector<std::string> out;
  for (const auto& [s, w] : kShapeNames) out.emplace_back(w);
  return out;
}

// One primitive in its model's space. Model-from-unit transform:
//   translate(centre) * Rz(rotation.z) * Ry(rotation.y) * Rx(rotation.x) * scale(scale)
// so x is turned first (runtime/trace/shapes.h).
struct Primitive {
  std::string name;
  Shape shape = Shape::Sphere;
  Vec3 centre{0, 0, 0};
  Vec3 rotation{0, 0, 0};  // degrees about x, y, z
  Vec3 scale{1, 1, 1};     // uniform scale s is {s, s, s}
  double tube = 0.25;      // torus: tube radius for a unit ring radius
  bool operator==(const Primitive&) const = default;
};

}  // namespace ctl::table
