#include "compiler/plan/collisions.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ctl {
namespace {

TEST(Collisions, ModelBoundHoldsEveryPrimitive) {
  decl::Model m;
  decl::Primitive s;
  s.shape = decl::Shape::Sphere;
  s.scale = {0.5, 0.5, 0.5};
  s.centre = {0, 1, 0};
  decl::Primitive ground;
  ground.shape = decl::Shape::Plane;
  ground.scale = {100, 100, 100};
  m.primitives = {s, ground};
  ModelBound b = modelBound(m);  // planes are not bodies
  EXPECT_EQ(b.centre, glm::dvec3(0, 1, 0));
  EXPECT_DOUBLE_EQ(b.radius, 0.5);
}

TEST(Collisions, ModelBoundIsCentredOnTheGeometryNotTheOrigin) {
  // A unit sphere at x = 10 and a cube of edge 2 at x = 12 (its bounding sphere, radius √3,
  // reaching 12 + √3): the box is x 9..12 + √3, and the sphere is centred on it.
  decl::Model m;
  decl::Primitive a;
  a.shape = decl::Shape::Sphere;
  a.centre = {10, 0, 0};
  decl::Primitive c;
  c.shape = decl::Shape::Cube;
  c.centre = {12, 0, 0};
  c.scale = {2, 2, 2};
  m.primitives = {a, c};
  ModelBound b = modelBound(m);
  double r = std::sqrt(3.0);
  double lo = std::min(9.0, 12 - r), hi = std::max(11.0, 12 + r);
  EXPECT_NEAR(b.centre.x, (lo + hi) / 2, 1e-12);
  EXPECT_NEAR(b.centre.y, 0, 1e-12);
  EXPECT_NEAR(b.centre.z, 0, 1e-12);
  EXPECT_NEAR(b.radius, std::max(std::fabs(10 - b.centre.x) + 1, 12 + r - b.centre.x), 1e-12);
  EXPECT_LT(b.radius, 4.0);  // about the origin it would be 12 + √3
  EXPECT_EQ(modelBound(decl::Model{}).radius, 0);
}

TEST(Collisions, OverlapsAreFrameRanges) {
  // Two unit spheres: b passes through a at frames 3..5 (centres closer than 2).
  std::vector<Body> a(8, Body{{0, 0, 0}, 1, true}), b;
  for (int i = 0; i < 8; ++i) b.push_back(Body{{double(i - 4) * 1.5, 0, 0}, 1, true});
  auto o = overlaps({a, b}, 1);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].first, 4);
  EXPECT_EQ(o[0].last, 6);
  b[4].present = false;  // cut at that frame: the range splits
  o = overlaps({a, b}, 1);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].last, 4);
  EXPECT_EQ(o[1].first, 6);
}

}  // namespace
}  // namespace ctl
