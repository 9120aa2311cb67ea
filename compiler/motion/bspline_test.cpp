#include "compiler/motion/bspline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

namespace ctl {
namespace {

using glm::dvec2;

constexpr double kEps = 1e-9;

// The points of fig 3.1's kind: a wandering track, unevenly spaced.
const std::vector<dvec2> kWander = {{0, 0}, {30, 10}, {45, 40}, {80, 35}, {90, 0}, {60, -20}};

void expectNear(dvec2 a, dvec2 b, double eps = kEps) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
}

// Bit-for-bit equality, which EXPECT_EQ on doubles gives.
void expectSame(const std::vector<dvec2>& a, const std::vector<dvec2>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << "point " << i;
    EXPECT_EQ(a[i].y, b[i].y) << "point " << i;
  }
}

BSpline solved(const std::vector<dvec2>& p, bool closed) {
  auto s = interpolateBSpline(p, closed);
  EXPECT_TRUE(s.ok()) << s.error().message;
  return *s;
}

// ------------------------------------------------------------------ solvers

TEST(Tridiagonal, SolvesAKnownSystem) {
  // x = (1,-1), (2,0), (3,1), (4,2) against a non-constant diagonally dominant matrix.
  const std::vector<dvec2> x = {{1, -1}, {2, 0}, {3, 1}, {4, 2}};
  const std::vector<double> sub = {0, 1, -2, 0.5}, diag = {5, 6, 7, 4}, super = {2, 1, 3, 0};
  std::vector<dvec2> rhs(4);
  for (size_t i = 0; i < 4; ++i) {
    rhs[i] = diag[i] * x[i];
    if (i > 0) rhs[i] += sub[i] * x[i - 1];
    if (i < 3) rhs[i] += super[i] * x[i + 1];
  }
  auto got = solveTridiagonal(sub, diag, super, rhs);
  ASSERT_TRUE(got);
  for (size_t i = 0; i < 4; ++i) expectNear((*got)[i], x[i], 1e-12);
}

TEST(Tridiagonal, SingleEquation) {
  const std::vector<double> z = {0}, d = {4};
  const std::vector<dvec2> rhs = {{8, -2}};
  auto got = solveTridiagonal(z, d, z, rhs);
  ASSERT_TRUE(got);
  expectNear((*got)[0], {2, -0.5}, 1e-15);
}

TEST(Tridiagonal, ZeroPivotAndBadSizesAreRefused) {
  const std::vector<double> z = {0, 0}, d = {0, 1};
  const std::vector<dvec2> rhs = {{1, 1}, {1, 1}};
  EXPECT_FALSE(solveTridiagonal(z, d, z, rhs));
  const std::vector<double> d3 = {1, 1, 1};
  EXPECT_FALSE(solveTridiagonal(z, d3, z, rhs));
  EXPECT_FALSE(solveTridiagonal({}, {}, {}, {}));
}

TEST(CyclicTridiagonal, SolvesAKnownSystemWithCorners) {
  const size_t n = 5;
  const std::vector<dvec2> x = {{1, 2}, {-3, 0.5}, {4, 4}, {0, -1}, {2.5, 7}};
  const std::vector<double> sub = {0, 1, 2, 1, -1}, diag = {6, 5, 7, 4, 5},
                            super = {1, -1, 2, 1, 0};
  const double upper = 2, lower = -1.5;  // A(0, n-1) and A(n-1, 0)
  std::vector<dvec2> rhs(n);
  for (size_t i = 0; i < n; ++i) {
    rhs[i] = diag[i] * x[i];
    if (i > 0) rhs[i] += sub[i] * x[i - 1];
    if (i + 1 < n) rhs[i] += super[i] * x[i + 1];
  }
  rhs[0] += upper * x[n - 1];
  rhs[n - 1] += lower * x[0];
  auto got = solveCyclicTridiagonal(sub, diag, super, upper, lower, rhs);
  ASSERT_TRUE(got);
  for (size_t i = 0; i < n; ++i) expectNear((*got)[i], x[i], 1e-12);
}

TEST(CyclicTridiagonal, ThreeByThreeAndTooSmall) {
  // n = 3, the smallest cyclic system: (4 1 1 / 1 4 1 / 1 1 4), every entry occupied.
  const std::vector<double> one = {1, 1, 1}, four = {4, 4, 4};
  const std::vector<dvec2> x = {{1, 0}, {0, 1}, {2, 3}};
  std::vector<dvec2> rhs(3);
  for (size_t i = 0; i < 3; ++i) rhs[i] = 4.0 * x[i] + x[(i + 1) % 3] + x[(i + 2) % 3];
  auto got = solveCyclicTridiagonal(one, four, one, 1, 1, rhs);
  ASSERT_TRUE(got);
  for (size_t i = 0; i < 3; ++i) expectNear((*got)[i], x[i], 1e-13);
  const std::vector<double> two = {1, 1};
  EXPECT_FALSE(solveCyclicTridiagonal(two, two, two, 1, 1, std::vector<dvec2>(2)));
}

TEST(CyclicTridiagonal, SingularIsRefused) {
  // The cyclic (-1 2 -1) Laplacian: every row sums to zero, the matrix is singular.
  const std::vector<double> sub = {0, -1, -1, -1}, diag = {2, 2, 2, 2}, super = {-1, -1, -1, 0};
  const std::vector<dvec2> rhs = {{1, 0}, {0, 0}, {0, 0}, {0, 0}};
  EXPECT_FALSE(solveCyclicTridiagonal(sub, diag, super, -1, -1, rhs));
}

// ------------------------------------------------------------------ interpolation

TEST(BSplineOpen, PassesThroughEveryPoint) {
  const BSpline s = solved(kWander, false);
  ASSERT_EQ(segmentCount(s), kWander.size() - 1);
  ASSERT_EQ(s.vertices.size(), kWander.size() + 2);
  for (size_t i = 0; i + 1 < kWander.size(); ++i) {
    expectNear(evaluateSegment(s, i, 0.0), kWander[i]);
    expectNear(evaluateSegment(s, i, 1.0), kWander[i + 1]);
  }
}

TEST(BSplineOpen, NaturalEndsAndEndVertices) {
  const BSpline s = solved(kWander, false);
  const size_t n = kWander.size() - 1;
  // V1 = P0 and V(n+1) = Pn exactly; the phantom ends mirror V2 and Vn.
  EXPECT_EQ(s.vertices[1], kWander.front());
  EXPECT_EQ(s.vertices[n + 1], kWander.back());
  expectNear(s.vertices[0], 2.0 * kWander.front() - s.vertices[2], 1e-12);
  expectNear(s.vertices[n + 2], 2.0 * kWander.back() - s.vertices[n], 1e-12);
  // Zero curvature at both ends.
  expectNear(segmentDerivative(s, 0, 0.0, 2), {0, 0});
  expectNear(segmentDerivative(s, n - 1, 1.0, 2), {0, 0});
}

TEST(BSplineOpen, C2AtEveryJoint) {
  const BSpline s = solved(kWander, false);
  for (size_t i = 0; i + 1 < segmentCount(s); ++i) {
    for (int order = 0; order <= 2; ++order) {
      SCOPED_TRACE(testing::Message() << "joint " << i << " order " << order);
      expectNear(segmentDerivative(s, i, 1.0, order), segmentDerivative(s, i + 1, 0.0, order));
    }
  }
}

TEST(BSplineOpen, TwoPointsGiveAStraightUniformLine) {
  const BSpline s = solved({{1, 2}, {7, 10}}, false);
  ASSERT_EQ(segmentCount(s), 1u);
  for (double t : {0.0, 0.25, 0.5, 0.75, 1.0})
    expectNear(evaluateSegment(s, 0, t), dvec2(1, 2) + t * dvec2(6, 8), 1e-12);
}

TEST(BSplineOpen, ThreePointsOneUnknown) {
  // 4 V2 = 6 P1 - P0 - P2.
  const BSpline s = solved({{0, 0}, {5, 5}, {10, 0}}, false);
  expectNear(s.vertices[2], (6.0 * dvec2(5, 5) - dvec2(0, 0) - dvec2(10, 0)) / 4.0, 1e-14);
  expectNear(evaluateSegment(s, 0, 1.0), {5, 5});
  expectNear(evaluateSegment(s, 1, 0.0), {5, 5});
}

TEST(BSplineOpen, EvenlySpacedCollinearPointsStayOnTheLine) {
  std::vector<dvec2> p;
  for (int i = 0; i < 6; ++i) p.push_back({2.0 * i, 3.0 * i});
  const BSpline s = solved(p, false);
  for (size_t i = 0; i < segmentCount(s); ++i)
    for (double t : {0.1, 0.5, 0.9})
      expectNear(evaluateSegment(s, i, t), p[i] + t * (p[i + 1] - p[i]), 1e-12);
}

TEST(BSplineClosed, PassesThroughEveryPointAndCloses) {
  const BSpline s = solved(kWander, true);
  const size_t m = kWander.size();
  ASSERT_EQ(segmentCount(s), m);
  ASSERT_EQ(s.vertices.size(), m);
  for (size_t i = 0; i < m; ++i) {
    expectNear(evaluateSegment(s, i, 0.0), kWander[i]);
    expectNear(evaluateSegment(s, i, 1.0), kWander[(i + 1) % m]);  // the last returns to P0
  }
}

TEST(BSplineClosed, C2AtEveryJointIncludingTheSeam) {
  const BSpline s = solved(kWander, true);
  const size_t m = segmentCount(s);
  for (size_t i = 0; i < m; ++i) {
    for (int order = 0; order <= 2; ++order) {
      SCOPED_TRACE(testing::Message() << "joint " << i << " order " << order);
      expectNear(segmentDerivative(s, i, 1.0, order),
                 segmentDerivative(s, (i + 1) % m, 0.0, order));
    }
  }
}

TEST(BSplineClosed, ControlVerticesDifferFromOpen) {
  // §3.2.2: the vertices at the ends differ between open and closed splines.
  const BSpline open = solved(kWander, false), closed = solved(kWander, true);
  EXPECT_GT(glm::distance(open.vertices[1], closed.vertices[0]), 1.0);
}

TEST(BSplineClosed, RegularPolygonIsSymmetric) {
  // Square: by symmetry V(j) = c P(j) with 6 = c (4 + 0) (the neighbours cancel): c = 1.5.
  const std::vector<dvec2> sq = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const BSpline s = solved(sq, true);
  for (size_t j = 0; j < 4; ++j) expectNear(s.vertices[j], 1.5 * sq[j], 1e-14);
  // Mid-segment points all at the same radius.
  const double r = glm::length(evaluateSegment(s, 0, 0.5));
  for (size_t i = 1; i < 4; ++i) EXPECT_NEAR(glm::length(evaluateSegment(s, i, 0.5)), r, 1e-14);
}

TEST(BSplineClosed, ThreePointsAndARepeatedFirstPoint) {
  const BSpline tri = solved({{0, 0}, {10, 0}, {5, 8}}, true);
  EXPECT_EQ(segmentCount(tri), 3u);
  // Giving the first point again at the end means the same closed curve.
  const BSpline again = solved({{0, 0}, {10, 0}, {5, 8}, {0, 0}}, true);
  EXPECT_EQ(segmentCount(again), 3u);
  expectSame(tri.vertices, again.vertices);
}

// ------------------------------------------------------------------ degenerate input

TEST(BSplineErrors, TooFewPoints) {
  EXPECT_FALSE(interpolateBSpline({}, false));
  auto one = interpolateBSpline(std::vector<dvec2>{{1, 1}}, false);
  EXPECT_FALSE(one);
  EXPECT_NE(one.error().message.find("at least 2"), std::string::npos) << one.error().message;
  auto two = interpolateBSpline(std::vector<dvec2>{{0, 0}, {1, 1}}, true);
  EXPECT_FALSE(two);
  EXPECT_NE(two.error().message.find("at least 3"), std::string::npos) << two.error().message;
  // Three points, the last closing onto the first, leave two.
  EXPECT_FALSE(interpolateBSpline(std::vector<dvec2>{{0, 0}, {1, 1}, {0, 0}}, true));
}

TEST(BSplineErrors, RepeatedPointNamesItsIndex) {
  auto s = interpolateBSpline(std::vector<dvec2>{{0, 0}, {1, 1}, {1, 1}, {2, 0}}, false);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().index, 2u);
  EXPECT_NE(s.error().message.find("repeats"), std::string::npos);
}

TEST(BSplineErrors, NonFinitePoint) {
  auto s = interpolateBSpline(std::vector<dvec2>{{0, 0}, {NAN, 1}, {2, 0}}, false);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().index, 1u);
  auto inf = interpolateBSpline(std::vector<dvec2>{{0, 0}, {1, INFINITY}, {2, 0}}, true);
  EXPECT_FALSE(inf);
}

TEST(BSplineErrors, EmptySplineEvaluatesToNothing) {
  const BSpline empty;
  EXPECT_EQ(segmentCount(empty), 0u);
  EXPECT_TRUE(evaluateBSpline(empty, 10).empty());
  EXPECT_TRUE(segmentPoints(empty, 0, 10).empty());
  EXPECT_TRUE(influencedSegments(empty, 0).empty());
  const BSpline s = solved(kWander, false);
  EXPECT_TRUE(evaluateBSpline(s, 0).empty());
  EXPECT_TRUE(segmentPoints(s, segmentCount(s), 10).empty());
}

// ------------------------------------------------------------------ evaluation

TEST(BSplineEvaluate, ResolutionGivesPointsPerSegment) {
  const BSpline s = solved(kWander, false);
  for (int res : {1, 10, 25}) {
    const auto pts = evaluateBSpline(s, res);
    ASSERT_EQ(pts.size(), segmentCount(s) * res + 1);
    for (size_t i = 0; i < kWander.size(); ++i) expectNear(pts[i * res], kWander[i]);
    for (size_t i = 0; i < segmentCount(s); ++i)
      expectNear(pts[i * res + res / 2], evaluateSegment(s, i, double(res / 2) / res), 1e-12);
  }
}

TEST(BSplineEvaluate, ClosedPolylineEndsExactlyOnItsStart) {
  const BSpline s = solved(kWander, true);
  const auto pts = evaluateBSpline(s, 10);
  ASSERT_EQ(pts.size(), kWander.size() * 10 + 1);
  EXPECT_EQ(pts.front(), pts.back());
  expectNear(pts.front(), kWander.front());
}

TEST(BSplineEvaluate, SegmentPointsAreSlicesOfThePolyline) {
  for (bool closed : {false, true}) {
    const BSpline s = solved(kWander, closed);
    const auto all = evaluateBSpline(s, 7);
    for (size_t i = 0; i < segmentCount(s); ++i) {
      const auto seg = segmentPoints(s, i, 7);
      expectSame(seg, std::vector<dvec2>(all.begin() + i * 7, all.begin() + (i + 1) * 7 + 1));
    }
  }
}

// ------------------------------------------------------------------ editing (§3.2.3)

TEST(BSplineEdit, InfluenceOfOpenVertices) {
  const BSpline s = solved(kWander, false);  // 5 segments, vertices 0..7
  using V = std::vector<size_t>;
  EXPECT_EQ(influencedSegments(s, 0), V({0}));
  EXPECT_EQ(influencedSegments(s, 1), V({0, 1}));
  EXPECT_EQ(influencedSegments(s, 3), V({0, 1, 2, 3}));
  EXPECT_EQ(influencedSegments(s, 4), V({1, 2, 3, 4}));
  EXPECT_EQ(influencedSegments(s, 6), V({3, 4}));
  EXPECT_EQ(influencedSegments(s, 7), V({4}));
  EXPECT_TRUE(influencedSegments(s, 8).empty());
  // Consistent with segmentVertices.
  for (size_t v = 0; v < s.vertices.size(); ++v)
    for (size_t seg = 0; seg < segmentCount(s); ++seg) {
      const auto idx = segmentVertices(s, seg);
      const bool uses = std::find(idx.begin(), idx.end(), v) != idx.end();
      const auto inf = influencedSegments(s, v);
      EXPECT_EQ(uses, std::find(inf.begin(), inf.end(), seg) != inf.end());
    }
}

TEST(BSplineEdit, InfluenceOfClosedVerticesWraps) {
  const BSpline s = solved(kWander, true);  // 6 segments
  using V = std::vector<size_t>;
  EXPECT_EQ(influencedSegments(s, 0), V({0, 1, 4, 5}));
  EXPECT_EQ(influencedSegments(s, 3), V({1, 2, 3, 4}));
  EXPECT_EQ(influencedSegments(s, 5), V({0, 3, 4, 5}));
  const BSpline tri = solved({{0, 0}, {10, 0}, {5, 8}}, true);
  EXPECT_EQ(influencedSegments(tri, 1), V({0, 1, 2}));
}

// Moves each vertex in turn; the segments it does not influence stay bit-identical.
void checkLocalControl(const BSpline& s) {
  const int res = 10;
  const auto before = evaluateBSpline(s, res);
  for (size_t v = 0; v < s.vertices.size(); ++v) {
    SCOPED_TRACE(testing::Message() << "vertex " << v);
    auto moved = moveVertex(s, v, s.vertices[v] + dvec2(7.5, -4.25));
    ASSERT_TRUE(moved);
    const auto after = evaluateBSpline(*moved, res);
    ASSERT_EQ(after.size(), before.size());
    const auto inf = influencedSegments(s, v);
    for (size_t seg = 0; seg < segmentCount(s); ++seg) {
      const bool influenced = std::find(inf.begin(), inf.end(), seg) != inf.end();
      const auto a = segmentPoints(s, seg, res), b = segmentPoints(*moved, seg, res);
      bool same = true;
      for (size_t k = 0; k < a.size(); ++k) same = same && a[k] == b[k];
      EXPECT_EQ(same, !influenced) << "segment " << seg;
      if (!influenced) {  // and the polyline's slice too
        for (int k = 1; k < res; ++k)
          EXPECT_EQ(before[seg * res + k], after[seg * res + k]) << "segment " << seg;
      }
    }
    // The local redraw gives exactly the full re-evaluation.
    auto redrawn = before;
    ASSERT_TRUE(reevaluateSegments(*moved, res, inf, redrawn));
    expectSame(redrawn, after);
  }
}

TEST(BSplineEdit, OpenMoveChangesOnlyInfluencedSegments) {
  checkLocalControl(solved(kWander, false));
}

TEST(BSplineEdit, ClosedMoveChangesOnlyInfluencedSegments) {
  checkLocalControl(solved(kWander, true));
}

TEST(BSplineEdit, MovedVertexKeepsC2AndOtherPoints) {
  const BSpline s = solved(kWander, false);
  auto moved = moveVertex(s, 3, {50, 60});
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->vertices[3], dvec2(50, 60));
  // Still C2 everywhere: continuity is in the basis, not the solve.
  for (size_t i = 0; i + 1 < segmentCount(*moved); ++i)
    for (int order = 0; order <= 2; ++order)
      expectNear(segmentDerivative(*moved, i, 1.0, order),
                 segmentDerivative(*moved, i + 1, 0.0, order));
  // P(k) = (V(k) + 4 V(k+1) + V(k+2)) / 6, so moving V3 moves P1..P3 off their points and
  // leaves P0, P4 and P5 interpolated.
  expectNear(evaluateSegment(*moved, 0, 0.0), kWander[0]);
  expectNear(evaluateSegment(*moved, 4, 0.0), kWander[4]);
  expectNear(evaluateSegment(*moved, 4, 1.0), kWander[5]);
  for (size_t k = 1; k <= 3; ++k)
    EXPECT_GT(glm::distance(evaluateSegment(*moved, k, 0.0), kWander[k]), 1.0) << k;
}

TEST(BSplineEdit, BadMovesAreRefused) {
  const BSpline s = solved(kWander, false);
  auto far = moveVertex(s, s.vertices.size(), {0, 0});
  ASSERT_FALSE(far);
  EXPECT_EQ(far.error().index, s.vertices.size());
  EXPECT_NE(far.error().message.find("8"), std::string::npos) << far.error().message;
  EXPECT_FALSE(moveVertex(s, 2, {NAN, 0}));
  auto poly = evaluateBSpline(s, 10);
  const std::vector<size_t> segs = {9};
  EXPECT_FALSE(reevaluateSegments(s, 10, segs, poly));
  EXPECT_FALSE(reevaluateSegments(s, 11, std::vector<size_t>{0}, poly));
}

}  // namespace
}  // namespace ctl
