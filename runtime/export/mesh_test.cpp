#include "runtime/export/mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <numbers>

#include "runtime/export/solid_mesh.h"
#include "runtime/trace/csg.h"

namespace ctl::runtime {
namespace {

// Closed and consistently wound: every directed edge appears once, and its reverse once.
bool closed(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const auto& t : m.triangles)
    for (int i = 0; i < 3; ++i) ++edges[{t[size_t(i)], t[size_t((i + 1) % 3)]}];
  for (const auto& [e, n] : edges) {
    if (n != 1) return false;
    auto back = edges.find({e.second, e.first});
    if (back == edges.end() || back->second != 1) return false;
  }
  return !m.triangles.empty();
}

// The enclosed volume by the divergence theorem: positive when the triangles face out.
double volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.points[t[0]], glm::cross(m.points[t[1]], m.points[t[2]])) / 6.0;
  return v;
}

TEST(UnitMesh, EveryPrimitiveIsClosedOutwardAndOfItsVolume) {
  const double pi = std::numbers::pi;
  const std::vector<std::pair<Shape, double>> expected = {
      {Shape::Cube, 1.0},
      {Shape::Sphere, 4.0 / 3.0 * pi},
      {Shape::Ellipsoid, 4.0 / 3.0 * pi},
      {Shape::Cylinder, pi},
      {Shape::Cone, pi / 3.0},
      {Shape::Torus, 2.0 * pi * pi * 0.25 * 0.25},
  };
  for (const auto& [kind, v] : expected) {
    const Mesh m = unitMesh(kind, 0.25);
    EXPECT_TRUE(closed(m)) << int(kind);
    // Inscribed polygons: 32 segments hold 99.4 % of a circle's area, the torus tube's 16
    // hold 97.4 %.
    EXPECT_NEAR(volume(m), v, 0.04 * v) << int(kind);
    EXPECT_LE(volume(m), v + 1e-9) << int(kind);
  }
  const Mesh plane = unitMesh(Shape::Plane, 0.25);
  EXPECT_TRUE(closed(plane));
  EXPECT_NEAR(volume(plane), std::pow(2 * kPlaneMeshExtent, 2) * kPlaneMeshExtent, 1e-6);
}

TEST(UnitMesh, AMirroringPlacementKeepsItOutward) {
  Mesh m = transformed(unitMesh(Shape::Cube, 0.25), glm::scale(Mat4(1.0), Vec3(-2, 1, 1)));
  EXPECT_NEAR(volume(m), 2.0, 1e-9);
}

TEST(SolidMesh, CgalResolvesACubeWithoutASphereToAClosedMesh) {
  Model model;
  Primitive cube, sphere;
  cube.shape = Shape::Cube;
  sphere.shape = Shape::Sphere;
  sphere.scale = {0.6, 0.6, 0.6};
  model.primitives = {cube, sphere};
  Solid s;
  s.tree.root = csgCombine(s.tree, CsgOp::Difference, csgLeaf(s.tree, 0), csgLeaf(s.tree, 1));
  const Mesh m = solidMesh(model, s, "test");
  EXPECT_TRUE(closed(m));
  // The sphere of radius 0.6 pokes out of the unit cube through each face's middle: a cap
  // of height 0.1 on each of six faces lies outside.
  const double pi = std::numbers::pi, cap = pi * 0.1 * 0.1 * (3 * 0.6 - 0.1) / 3.0;
  const double inside = 4.0 / 3.0 * pi * 0.216 - 6 * cap;
  EXPECT_NEAR(volume(m), 1.0 - inside, 0.02);

  Solid both;
  both.tree.root =
      csgCombine(both.tree, CsgOp::Intersection, csgLeaf(both.tree, 0), csgLeaf(both.tree, 1));
  const Mesh common = solidMesh(model, both, "test");
  EXPECT_TRUE(closed(common));
  EXPECT_NEAR(volume(common), inside, 0.02);
}

}  // namespace
}  // namespace ctl::runtime
