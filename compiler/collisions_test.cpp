#include "compiler/collisions.h"

#include <gtest/gtest.h>

namespace ctl {
namespace {

TEST(Collisions, ModelRadiusHoldsEveryPrimitive) {
  decl::Model m;
  decl::Primitive s;
  s.kind = decl::PrimitiveKind::Sphere;
  s.scale = {0.5, 0.5, 0.5};
  s.center = {0, 1, 0};
  decl::Primitive ground;
  ground.kind = decl::PrimitiveKind::Plane;
  ground.scale = {100, 100, 100};
  m.primitives = {s, ground};
  EXPECT_DOUBLE_EQ(modelRadius(m), 1.5);  // planes are not bodies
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
