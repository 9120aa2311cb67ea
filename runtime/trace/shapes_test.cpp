#include "runtime/trace/shapes.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace ctl::runtime {
namespace {

SpanList spansOf(Shape kind, Vec3 origin, Vec3 direction, double tube = 0.25) {
  SpanList out;
  intersectUnit(kind, tube, Ray{origin, direction}, 7, out);
  return out;
}

void expectVec(const Vec3& got, const Vec3& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

TEST(Shapes, SphereHasRadiusOne) {
  const SpanList s = spansOf(Shape::Sphere, {0, 0, -5}, {0, 0, 1});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].in.t, 4.0);
  EXPECT_DOUBLE_EQ(s[0].out.t, 6.0);
  expectVec(s[0].in.normal, {0, 0, -1});
  expectVec(s[0].out.normal, {0, 0, 1});
  EXPECT_EQ(s[0].in.leaf, 7);
  EXPECT_TRUE(spansOf(Shape::Sphere, {0, 1.001, -5}, {0, 0, 1}).empty());
}

TEST(Shapes, SphereKeepsPrecisionFarAway) {
  // A ray from a million units away still lands on the surface to ~1e-9.
  const SpanList s = spansOf(Shape::Sphere, {0.6, 0, -1e6}, {0, 0, 1});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].in.t, 1e6 - 0.8, 1e-9);
}

TEST(Shapes, TIsMeasuredInDirectionLengths) {
  const SpanList s = spansOf(Shape::Sphere, {0, 0, -5}, {0, 0, 2});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].in.t, 2.0);
  EXPECT_DOUBLE_EQ(s[0].out.t, 3.0);
}

TEST(Shapes, RayStartingInsideHasNegativeEntry) {
  const SpanList s = spansOf(Shape::Sphere, {0, 0, 0}, {1, 0, 0});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].in.t, -1.0);
  EXPECT_DOUBLE_EQ(s[0].out.t, 1.0);
}

TEST(Shapes, CubeHasEdgeOne) {
  const SpanList s = spansOf(Shape::Cube, {0.2, 0.3, -3}, {0, 0, 1});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].in.t, 2.5);
  EXPECT_DOUBLE_EQ(s[0].out.t, 3.5);
  expectVec(s[0].in.normal, {0, 0, -1});
  expectVec(s[0].out.normal, {0, 0, 1});
  // Diagonal through the corner region: enters by x, leaves by y.
  const SpanList d = spansOf(Shape::Cube, {-1, -0.2, 0}, {1, 1, 0});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].in.t, 0.5);
  EXPECT_DOUBLE_EQ(d[0].out.t, 0.7);
  expectVec(d[0].in.normal, {-1, 0, 0});
  expectVec(d[0].out.normal, {0, 1, 0});
  EXPECT_TRUE(spansOf(Shape::Cube, {0.51, 0, -3}, {0, 0, 1}).empty());
}

TEST(Shapes, CylinderRadiusOneHeightOne) {
  const SpanList side = spansOf(Shape::Cylinder, {-3, 0.4, 0}, {1, 0, 0});
  ASSERT_EQ(side.size(), 1u);
  EXPECT_DOUBLE_EQ(side[0].in.t, 2.0);
  EXPECT_DOUBLE_EQ(side[0].out.t, 4.0);
  expectVec(side[0].in.normal, {-1, 0, 0});
  const SpanList axial = spansOf(Shape::Cylinder, {0.5, -3, 0.5}, {0, 1, 0});
  ASSERT_EQ(axial.size(), 1u);
  EXPECT_DOUBLE_EQ(axial[0].in.t, 2.5);
  EXPECT_DOUBLE_EQ(axial[0].out.t, 3.5);
  expectVec(axial[0].in.normal, {0, -1, 0});
  expectVec(axial[0].out.normal, {0, 1, 0});
  EXPECT_TRUE(spansOf(Shape::Cylinder, {-3, 0.6, 0}, {1, 0, 0}).empty());
  // Enters by the side, leaves by the top cap.
  const SpanList slant = spansOf(Shape::Cylinder, {-2, -0.5, 0}, {1, 0.5, 0});
  ASSERT_EQ(slant.size(), 1u);
  EXPECT_DOUBLE_EQ(slant[0].in.t, 1.0);
  EXPECT_DOUBLE_EQ(slant[0].out.t, 2.0);
  expectVec(slant[0].out.normal, {0, 1, 0});
}

TEST(Shapes, ConeApexUpBaseRadiusOne) {
  // At y = 0 the radius is 0.5.
  const SpanList mid = spansOf(Shape::Cone, {-3, 0, 0}, {1, 0, 0});
  ASSERT_EQ(mid.size(), 1u);
  EXPECT_NEAR(mid[0].in.t, 2.5, 1e-12);
  EXPECT_NEAR(mid[0].out.t, 3.5, 1e-12);
  const Vec3 n = glm::normalize(mid[0].in.normal);
  expectVec(n, glm::normalize(Vec3(-1, 1, 0)));
  // Up the axis: base cap at y = -0.5, apex at y = 0.5.
  const SpanList axis = spansOf(Shape::Cone, {0, -2, 0}, {0, 1, 0});
  ASSERT_EQ(axis.size(), 1u);
  EXPECT_NEAR(axis[0].in.t, 1.5, 1e-12);
  EXPECT_NEAR(axis[0].out.t, 2.5, 1e-12);
  expectVec(axis[0].in.normal, {0, -1, 0});
  // Downward from above the apex through the side into the base.
  const SpanList down = spansOf(Shape::Cone, {0.5, 2, 0}, {0, -1, 0});
  ASSERT_EQ(down.size(), 1u);
  EXPECT_NEAR(down[0].in.t, 2.0, 1e-12);  // side at y = 0
  EXPECT_NEAR(down[0].out.t, 2.5, 1e-12);
  // Nothing above the apex (the quadric's upper nappe is not part of the cone).
  EXPECT_TRUE(spansOf(Shape::Cone, {-3, 0.8, 0}, {1, 0, 0}).empty());
  EXPECT_TRUE(spansOf(Shape::Cone, {-3, 0.4, 0.2}, {1, 0, 0}).empty());
}

TEST(Shapes, PlaneIsTheHalfSpaceBelowY0) {
  const SpanList down = spansOf(Shape::Plane, {3, 2, 1}, {0, -1, 0});
  ASSERT_EQ(down.size(), 1u);
  EXPECT_DOUBLE_EQ(down[0].in.t, 2.0);
  EXPECT_TRUE(std::isinf(down[0].out.t));
  expectVec(down[0].in.normal, {0, 1, 0});
  const SpanList up = spansOf(Shape::Plane, {0, -2, 0}, {0, 1, 1});
  ASSERT_EQ(up.size(), 1u);
  EXPECT_TRUE(std::isinf(up[0].in.t));
  EXPECT_DOUBLE_EQ(up[0].out.t, 2.0);
  EXPECT_TRUE(spansOf(Shape::Plane, {0, 1, 0}, {1, 0, 0}).empty());
  EXPECT_EQ(spansOf(Shape::Plane, {0, -1, 0}, {1, 0, 0}).size(), 1u);
}

TEST(Shapes, TorusFourCrossingsThroughTheHole) {
  const SpanList s = spansOf(Shape::Torus, {-5, 0, 0}, {1, 0, 0});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].in.t, 3.75, 1e-12);
  EXPECT_NEAR(s[0].out.t, 4.25, 1e-12);
  EXPECT_NEAR(s[1].in.t, 5.75, 1e-12);
  EXPECT_NEAR(s[1].out.t, 6.25, 1e-12);
  expectVec(glm::normalize(s[0].in.normal), {-1, 0, 0});
  expectVec(glm::normalize(s[0].out.normal), {1, 0, 0});
  expectVec(glm::normalize(s[1].in.normal), {-1, 0, 0});
  // Through the tube vertically.
  const SpanList v = spansOf(Shape::Torus, {0, 3, 1.1}, {0, -1, 0});
  ASSERT_EQ(v.size(), 1u);
  const double half = std::sqrt(0.25 * 0.25 - 0.1 * 0.1);
  EXPECT_NEAR(v[0].in.t, 3 - half, 1e-12);
  EXPECT_NEAR(v[0].out.t, 3 + half, 1e-12);
  expectVec(glm::normalize(v[0].in.normal), glm::normalize(Vec3(0, half, 0.1)), 1e-9);
  // Down through the hole: nothing.
  EXPECT_TRUE(spansOf(Shape::Torus, {0, 3, 0}, {0, -1, 0}).empty());
  // Tube radius is a parameter.
  const SpanList fat = spansOf(Shape::Torus, {-5, 0, 0}, {1, 0, 0}, 0.5);
  ASSERT_EQ(fat.size(), 2u);
  EXPECT_NEAR(fat[0].in.t, 3.5, 1e-12);
}

TEST(Shapes, TorusCrossingsLieOnTheSurfaceForObliqueAndDistantRays) {
  // Every reported crossing satisfies the implicit equation to near machine precision,
  // even for rays from far away, grazing the tube, and at odd angles.
  const double r = 0.3;
  int crossings = 0;
  for (int i = 0; i < 200; ++i) {
    const double a = 0.1 + i * 0.0317, b = 0.05 * (i % 17) - 0.4;
    const Vec3 dir = glm::normalize(Vec3(std::cos(a), b, std::sin(a * 1.7)));
    const Vec3 aim(0.9 * std::sin(i * 0.37), 0.3 * std::cos(i * 0.91), 0.8 * std::cos(i * 0.23));
    const double far = (i % 3 == 0) ? 1e4 : 7.0;
    const Vec3 origin = aim - far * dir;
    const SpanList s = spansOf(Shape::Torus, origin, dir, r);
    for (const Span& span : s) {
      for (const Boundary& b : {span.in, span.out}) {
        const Vec3 p = origin + b.t * dir;
        const double ring = std::hypot(p.x, p.z) - 1.0;
        EXPECT_NEAR(std::hypot(ring, p.y), r, 1e-7 * (far > 100 ? 100 : 1));
        ++crossings;
      }
      EXPECT_LT(span.in.t, span.out.t);
    }
  }
  EXPECT_GT(crossings, 100);
}

TEST(Shapes, PolynomialRootsAreIsolatedAndPrecise) {
  double roots[4];
  // (x - 1)(x - 2)(x - 3)(x - 4) = x^4 - 10x^3 + 35x^2 - 50x + 24
  const double quartic[5] = {24, -50, 35, -10, 1};
  ASSERT_EQ(polynomialRoots(quartic, -10, 10, roots), 4);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(roots[i], i + 1.0, 1e-13);
  EXPECT_EQ(polynomialRoots(quartic, 1.5, 3.5, roots), 2);
  EXPECT_NEAR(roots[0], 2.0, 1e-13);
  // Two roots 1e-6 apart, which closed-form quartic formulas typically lose. Both are
  // found, as precisely as the rounded coefficients determine them (~1e-10).
  const double e = 1e-6;
  // (x - 1)(x - 1 - e)(x^2 + 1)
  const double p = 2.0 + e, q = 1.0 + e;  // (x-1)(x-1-e) = x^2 - p x + q
  const double close[5] = {q, -p, 1.0 + q, -p, 1.0};
  ASSERT_EQ(polynomialRoots(close, -5, 5, roots), 2);
  EXPECT_NEAR(roots[0], 1.0, 1e-9);
  EXPECT_NEAR(roots[1], 1.0 + e, 1e-9);
  // A double root that only touches zero is not a crossing.
  const double touch[3] = {1, -2, 1};
  EXPECT_EQ(polynomialRoots(touch, -5, 5, roots), 0);
  // A leading zero coefficient lowers the degree.
  const double linear[3] = {-3, 2, 0};
  ASSERT_EQ(polynomialRoots(linear, -5, 5, roots), 1);
  EXPECT_DOUBLE_EQ(roots[0], 1.5);
}

TEST(Shapes, PrimitiveMatrixScalesRotatesThenTranslates) {
  Primitive p;
  p.shape = Shape::Cube;
  p.centre = {1, 2, 3};
  p.scale = {2, 1, 1};
  p.rotation = {0, 90, 0};  // +z turns toward +x, so the long x edge lies along -z
  const Mat4 m = primitiveMatrix(p);
  expectVec(Vec3(m * glm::dvec4(0.5, 0, 0, 1)), {1, 2, 2});
  expectVec(Vec3(m * glm::dvec4(0, 0, 0.5, 1)), {1.5, 2, 3});
  Primitive x;
  x.rotation = {90, 0, 0};  // +y turns toward +z
  expectVec(Vec3(primitiveMatrix(x) * glm::dvec4(0, 1, 0, 0)), {0, 0, 1});
  Primitive z;
  z.rotation = {0, 0, 90};  // +x turns toward +y
  expectVec(Vec3(primitiveMatrix(z) * glm::dvec4(1, 0, 0, 0)), {0, 1, 0});
  // x is turned first, then z.
  Primitive xz;
  xz.rotation = {90, 0, 90};
  expectVec(Vec3(primitiveMatrix(xz) * glm::dvec4(0, 1, 0, 0)), {0, 0, 1});
  expectVec(Vec3(primitiveMatrix(xz) * glm::dvec4(0, 0, 1, 0)), {1, 0, 0});
}

TEST(Shapes, BoundsCoverTheUnitShapes) {
  const Aabb torus = unitBounds(Shape::Torus, 0.25);
  EXPECT_DOUBLE_EQ(torus.hi.x, 1.25);
  EXPECT_DOUBLE_EQ(torus.hi.y, 0.25);
  const Aabb cube = unitBounds(Shape::Cube, 0);
  EXPECT_DOUBLE_EQ(cube.lo.x, -0.5);
  Primitive p;
  p.centre = {0, 1, 0};
  p.scale = {0.7, 0.7, 0.7};
  const Aabb head = transformBounds(primitiveMatrix(p), unitBounds(p.shape, 0));
  expectVec(head.lo, {-0.7, 0.3, -0.7});
  expectVec(head.hi, {0.7, 1.7, 0.7});
}

// The tracer's path for a part of one primitive (firstUnitSpan) against the list it
// stands for, filtered as the tracer filters it: the same span, bit for bit, or none,
// on random rays and windows for every kind, with rays starting inside, tangent rays,
// rays along the axes and through edges and corners.
bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool sameBoundary(const Boundary& a, const Boundary& b) {
  return sameBits(a.t, b.t) && sameBits(a.normal.x, b.normal.x) &&
         sameBits(a.normal.y, b.normal.y) && sameBits(a.normal.z, b.normal.z) && a.leaf == b.leaf;
}

TEST(Shapes, FirstUnitSpanIsTheFilteredListsFirstSpanBitForBit) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kMinLength = 1e-9;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0), unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, 7);
  // Rays the random ones rarely give: tangent, along the axes, through edges, corners
  // and the torus's hole, from inside and from far away.
  std::vector<Ray> rays = {
      {{1, 0, -5}, {0, 0, 1}},       {{0.5, 0.5, -5}, {0, 0, 1}},  {{0, 0, -5}, {0, 0, 1}},
      {{0, 0, 0}, {1, 0, 0}},        {{0, 5, 0}, {0, -1, 0}},      {{0, 0.5, -5}, {0, 0, 1}},
      {{-5, -0.5, -0.5}, {1, 0, 0}}, {{0.1, 0.2, 0.3}, {0, 1, 0}}, {{1e6, 0.3, 2}, {-1, 0, 0}},
      {{2, 0, 0}, {-1, 0, 0}},       {{0, 0, 0}, {0, 1, 0}},       {{0, -0.25, -5}, {0, 0, 1}},
      {{-5, -5, -5}, {1, 1, 1}},     {{0.5, 0.5, 0.5}, {1, 1, 1}}, {{0, 1, 0}, {1, 0, 0}},
      {{0, 0.5, -5}, {0, -0.1, 1}},  {{1.25, 0, -5}, {0, 0, 1}},   {{0, 0, 0}, {0, 0, 0}},
  };
  for (int i = 0; i < 4000; ++i) {
    Vec3 d(unit(random), unit(random), unit(random));
    const int zeros = pick(random);  // some components exactly zero, some rays along an axis
    if (zeros & 1) d.x = 0.0;
    if (zeros & 2) d.y = 0.0;
    if ((zeros & 4) && (d.x != 0.0 || d.y != 0.0)) d.z = 0.0;
    rays.push_back({Vec3(coordinate(random), coordinate(random), coordinate(random)), d});
  }
  const double windows[][2] = {{-kInf, kInf}, {1e-6, kInf}, {0.0, 2.0}, {0.5, 0.75}, {3.0, 1.0}};
  int found = 0, compared = 0;
  for (const Shape kind : {Shape::Sphere, Shape::Ellipsoid, Shape::Cube, Shape::Cylinder,
                           Shape::Cone, Shape::Plane, Shape::Torus}) {
    for (const Ray& ray : rays) {
      SpanList all;
      intersectUnit(kind, 0.3, ray, 5, all);
      for (const auto& w : windows) {
        const Span* want = nullptr;
        for (const Span& s : all) {
          if (s.out.t > w[0] && s.in.t < w[1] && s.out.t - s.in.t > kMinLength) {
            want = &s;
            break;
          }
        }
        Span got;
        const bool hit = firstUnitSpan(kind, 0.3, ray, 5, w[0], w[1], kMinLength, got);
        ++compared;
        ASSERT_EQ(hit, want != nullptr) << static_cast<int>(kind) << " ray " << ray.origin.x << " "
                                        << ray.origin.y << " " << ray.origin.z;
        if (!hit) continue;
        ++found;
        EXPECT_TRUE(sameBoundary(got.in, want->in) && sameBoundary(got.out, want->out))
            << static_cast<int>(kind) << " t " << got.in.t << " vs " << want->in.t;
      }
    }
  }
  EXPECT_GT(found, compared / 8);  // the rays do meet the shapes
}

// The torus as it was before its early rejection (clearOfTorus): the quartic solved for
// every ray through the bounding sphere. Kept verbatim as the reference.
void referenceTorus(const Ray& ray, double r, int leaf, SpanList& out) {
  auto valueAt = [](const double* c, double x) {
    double f = 0.0;
    for (int i = 5; i-- > 0;) f = f * x + c[i];
    return f;
  };
  const double len = glm::length(ray.direction);
  if (len == 0.0 || r <= 0.0) return;
  const Vec3 d = ray.direction / len;
  const double t0 = -glm::dot(ray.origin, d);
  const Vec3 q = ray.origin + t0 * d;
  const double bound = 1.0 + r;
  const double qq = glm::dot(q, q);
  if (qq >= bound * bound) return;
  const double h = std::sqrt(bound * bound - qq) * (1.0 + 1e-6) + 1e-9;
  const double k = qq + 1.0 - r * r;
  const double a = d.x * d.x + d.z * d.z;
  const double b = q.x * d.x + q.z * d.z;
  const double c = q.x * q.x + q.z * q.z;
  const double coeffs[5] = {k * k - 4.0 * c, -8.0 * b, 2.0 * k - 4.0 * a, 0.0, 1.0};
  double roots[4];
  const int n = polynomialRoots(coeffs, -h, h, roots);
  auto at = [&](double u) {
    const double t = (t0 + u) / len;
    const Vec3 p = ray.origin + t * ray.direction;
    const double s = glm::dot(p, p) + 1.0 - r * r;
    return Boundary{t, 4.0 * s * p - 8.0 * Vec3(p.x, 0.0, p.z), leaf};
  };
  for (int i = 0; i + 1 < n; ++i) {
    if (valueAt(coeffs, 0.5 * (roots[i] + roots[i + 1])) < 0.0) {
      const Boundary in = at(roots[i]), ex = at(roots[i + 1]);
      if (in.t < ex.t) out.push_back(Span{in, ex});
      ++i;
    }
  }
}

// The torus's early rejection and its own solver (torusRoots) change nothing: on random
// rays and on rays built to be hard (grazing the tube at distances from 0 to beyond the
// clearance, tangent to the slab, through the hole, along the axis, from far away), its
// spans are the reference's bit for bit, for thin, medium and fat tubes, and so is
// firstUnitSpan's first span in a window. (With the clearance set to 0 the rays through
// the hole make it fail; that is how it was checked.)
TEST(Shapes, TorusSpansAreTheReferencesBitForBit) {
  std::mt19937_64 random(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), angle(0.0, 6.283185307179586);
  const double offsets[] = {0.0,   1e-16, -1e-16, 1e-13, -1e-13, 1e-10, -1e-10, 1e-7,
                            -1e-7, 1e-5,  -1e-5,  1e-3,  -1e-3,  2e-3,  -2e-3,  0.05};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int rays = 0, hits = 0, windowed = 0;
  for (const double r : {0.3, 0.25, 0.05, 0.5, 0.9, 1e-4, 0.95}) {
    std::vector<Ray> set;
    for (int i = 0; i < 40000; ++i) {  // random, from near and far
      const Vec3 d = glm::normalize(Vec3(unit(random), unit(random), unit(random)));
      const Vec3 aim(1.5 * unit(random), (r + 0.1) * unit(random), 1.5 * unit(random));
      const double far = i % 4 == 0 ? 1e4 : i % 4 == 1 ? 50.0 : 3.0 * (1.0 + unit(random));
      set.push_back({aim - far * d, d * (i % 3 == 0 ? 0.37 : 1.0)});
    }
    for (int i = 0; i < 20000; ++i) {  // tangent to the tube, then pushed off it
      const double theta = angle(random), phi = angle(random);
      const Vec3 ring(std::cos(theta), 0.0, std::sin(theta));
      const Vec3 n = std::cos(phi) * ring + Vec3(0.0, std::sin(phi), 0.0);
      const Vec3 p = ring + r * n;
      // A unit tangent: any mix of the tube's two tangent directions.
      const Vec3 along(-std::sin(theta), 0.0, std::cos(theta));
      const Vec3 across = glm::cross(n, along);
      const double mix = angle(random);
      const Vec3 t = std::cos(mix) * along + std::sin(mix) * across;
      const double off = offsets[i % 16];
      set.push_back({p + off * n - 3.0 * t, t});
    }
    for (int i = 0; i < 8000; ++i) {  // tangent to the slab, through the hole, on the axis
      const double off = offsets[i % 16], y = (i % 2 ? r : -r) + off;
      const double theta = angle(random);
      const Vec3 flat(std::cos(theta), 0.0, std::sin(theta));
      set.push_back({Vec3(unit(random), y, unit(random)) - 3.0 * flat, flat});
      set.push_back({Vec3(0.0, y, 1.0 + off) - 3.0 * flat, flat});
      const Vec3 hole(0.2 * unit(random), 3.0, 0.2 * unit(random));
      set.push_back({hole, Vec3(unit(random) * 0.3, -1.0, unit(random) * 0.3)});
      set.push_back(
          {Vec3((1.0 - r - off) * flat.x, 2.0, (1.0 - r - off) * flat.z), Vec3(0.0, -1.0, 0.0)});
      set.push_back(
          {Vec3((1.0 + r + off) * flat.x, -2.0, (1.0 + r + off) * flat.z), Vec3(0.0, 1.0, 0.0)});
    }
    set.push_back({Vec3(0.0, 5.0, 0.0), Vec3(0.0, -1.0, 0.0)});
    set.push_back({Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)});
    set.push_back({Vec3(-5.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0)});
    set.push_back({Vec3(-5.0, r, 1.0), Vec3(1.0, 0.0, 0.0)});
    set.push_back({Vec3(1.0 + r, 0.0, -5.0), Vec3(0.0, 0.0, 1.0)});
    set.push_back({Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.0, 0.0)});
    for (const Ray& ray : set) {
      SpanList got, want;
      intersectUnit(Shape::Torus, r, ray, 3, got);
      referenceTorus(ray, r, 3, want);
      ++rays;
      hits += want.empty() ? 0 : 1;
      ASSERT_EQ(got.size(), want.size())
          << "r " << r << " origin " << ray.origin.x << " " << ray.origin.y << " " << ray.origin.z;
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_TRUE(sameBoundary(got[i].in, want[i].in) && sameBoundary(got[i].out, want[i].out))
            << "r " << r << " t " << got[i].in.t << " vs " << want[i].in.t;
      }
      // firstUnitSpan, which stops at the first span in its window and skips chords
      // wholly outside it, against the reference filtered, on windows ending exactly at
      // and an ulp beside the spans' ends and the bounding sphere's chord's.
      std::vector<std::pair<double, double>> windows = {{-kInf, kInf}, {1e-6, kInf}};
      const double len = glm::length(ray.direction);
      if (len > 0.0 && rays % 8 == 0) {
        const Vec3 d = ray.direction / len;
        const double t0 = -glm::dot(ray.origin, d);
        const Vec3 q = ray.origin + t0 * d;
        const double h =
            std::sqrt(std::max(0.0, (1 + r) * (1 + r) - glm::dot(q, q))) * (1.0 + 1e-6) + 1e-9;
        for (const double t : {(t0 + h) / len, (t0 - h) / len})
          for (const double w : {t, std::nextafter(t, -kInf), std::nextafter(t, kInf)})
            windows.insert(windows.end(), {{w, kInf}, {-kInf, w}});
      }
      for (const Span& span : want)
        for (const double t : {span.in.t, span.out.t})
          for (const double w : {t, std::nextafter(t, -kInf), std::nextafter(t, kInf)})
            windows.insert(windows.end(), {{w, kInf}, {-kInf, w}, {w, w + 0.3}});
      for (const auto& [lo, hi] : windows) {
        const Span* first = nullptr;
        for (const Span& span : want) {
          if (span.out.t > lo && span.in.t < hi && span.out.t - span.in.t > 1e-9) {
            first = &span;
            break;
          }
        }
        Span one;
        ASSERT_EQ(firstUnitSpan(Shape::Torus, r, ray, 3, lo, hi, 1e-9, one), first != nullptr)
            << "r " << r << " window " << lo << " " << hi;
        if (first) {
          ASSERT_TRUE(sameBoundary(one.in, first->in) && sameBoundary(one.out, first->out));
          ++windowed;
        }
      }
    }
  }
  EXPECT_GT(hits, rays / 10);  // the rays do meet the torus
  EXPECT_GT(windowed, hits);
  EXPECT_GT(rays, 400000);
}

}  // namespace
}  // namespace ctl::runtime
