#include "compiler/motion/track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>
#include <vector>

namespace ctl {
namespace {

using glm::dvec2;
constexpr double kPi = std::numbers::pi;

void expectNear(dvec2 a, dvec2 b, double eps = 1e-9) {
  EXPECT_NEAR(a.x, b.x, eps);
  EXPECT_NEAR(a.y, b.y, eps);
}

Track make(Outcome<Track> t) {
  EXPECT_TRUE(t.ok()) << t.error().message;
  return t.ok() ? *std::move(t) : Track{};
}

// 3-4-5 then straight up z: lengths 5 and 6.
Track bent() {
  return make(polylineTrack(std::vector<dvec2>{{0, 0}, {3, 4}, {3, 10}}));
}
// The L: along +x for 10, then along +z for 10.
Track ell() {
  return make(polylineTrack(std::vector<dvec2>{{0, 0}, {10, 0}, {10, 10}}));
}

// ------------------------------------------------------------------ polyline, arc length

TEST(Polyline, ArcLengthIsTheSumOfItsSegments) {
  const Track t = bent();
  EXPECT_EQ(t.kind, TrackKind::Polyline);
  EXPECT_FALSE(t.closed);
  ASSERT_EQ(t.cumulative.size(), 3u);
  EXPECT_DOUBLE_EQ(t.cumulative[1], 5.0);
  EXPECT_DOUBLE_EQ(trackLength(t), 11.0);
}

TEST(Polyline, PointAtDistancePlacesTheResidue) {
  const Track t = bent();
  expectNear(pointAt(t, 0.0), {0, 0});
  expectNear(pointAt(t, 2.5), {1.5, 2});  // residue 2.5 on the first segment
  expectNear(pointAt(t, 5.0), {3, 4});    // exactly the joint
  expectNear(pointAt(t, 8.0), {3, 7});    // 5 engulfed, residue 3 on the second
  expectNear(pointAt(t, 11.0), {3, 10});
  const TrackLocation at8 = locate(t, 8.0);
  EXPECT_EQ(at8.segment, 1u);
  EXPECT_DOUBLE_EQ(at8.residue, 3.0);
  const TrackLocation at5 = locate(t, 5.0);  // a joint starts the following segment
  EXPECT_EQ(at5.segment, 1u);
  EXPECT_EQ(at5.residue, 0.0);
  const TrackLocation end = locate(t, 11.0);  // but the end stays on the last
  EXPECT_EQ(end.segment, 1u);
  EXPECT_DOUBLE_EQ(end.residue, 6.0);
}

TEST(Polyline, PointAtDistanceClamps) {
  const Track t = bent();
  expectNear(pointAt(t, -3.0), {0, 0});
  expectNear(pointAt(t, 1e9), {3, 10});
  expectNear(pointAt(t, INFINITY), {3, 10});
  expectNear(pointAt(t, NAN), {0, 0});
  EXPECT_EQ(pointAt(t, trackLength(t)), dvec2(3, 10));  // the end exactly
}

TEST(Polyline, ThesisFigure35ResidueWithXUpZDown) {
  // Fig 3.5: x increasing, z decreasing; p = Q + r (sin θ, -cos θ), θ from -z toward +x.
  const dvec2 q(2, 9), r(8, 1);  // a 6-8-10 segment
  const Track t = make(polylineTrack(std::vector<dvec2>{{2, 15}, q, r}));
  const double theta = std::atan2(6.0, 8.0);
  for (double res : {0.0, 2.5, 7.0, 10.0}) {
    SCOPED_TRACE(res);
    expectNear(pointAt(t, 6.0 + res), q + res * dvec2(std::sin(theta), -std::cos(theta)));
  }
}

TEST(Polyline, ClosedAddsTheSegmentBackToTheStart) {
  const std::vector<dvec2> sq = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const Track t = make(polylineTrack(sq, true));
  EXPECT_TRUE(t.closed);
  ASSERT_EQ(t.points.size(), 5u);
  EXPECT_EQ(t.points.back(), t.points.front());
  EXPECT_DOUBLE_EQ(trackLength(t), 16.0);
  expectNear(pointAt(t, 14.0), {0, 2});
  // Giving the start again at the end is the same closed track.
  std::vector<dvec2> again = sq;
  again.push_back(sq.front());
  const Track u = make(polylineTrack(again, true));
  EXPECT_EQ(u.points, t.points);
  // And an open track drawn back to its start is closed too, geometrically.
  EXPECT_TRUE(make(polylineTrack(again)).closed);
}

TEST(Polyline, DegenerateInputIsAnError) {
  auto none = polylineTrack({});
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("at least 2"), std::string::npos) << none.error().message;
  EXPECT_FALSE(polylineTrack(std::vector<dvec2>{{1, 2}}));
  EXPECT_FALSE(polylineTrack(std::vector<dvec2>{{1, 2}}, true));
  auto rep = polylineTrack(std::vector<dvec2>{{0, 0}, {1, 0}, {1, 0}});
  ASSERT_FALSE(rep);
  EXPECT_EQ(rep.error().index, 2u);
  auto nan = polylineTrack(std::vector<dvec2>{{0, 0}, {1, NAN}});
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().index, 1u);
  // Two points closed: there and back again is a real track.
  const Track back = make(polylineTrack(std::vector<dvec2>{{0, 0}, {0, 5}}, true));
  EXPECT_DOUBLE_EQ(trackLength(back), 10.0);
}

TEST(Fraction, OfTheTrack) {
  const Track t = bent();
  EXPECT_DOUBLE_EQ(distanceAtFraction(t, 0.5), 5.5);
  EXPECT_EQ(distanceAtFraction(t, 1.0), 11.0);
  EXPECT_EQ(distanceAtFraction(t, 0.0), 0.0);
  EXPECT_EQ(distanceAtFraction(t, -0.5), 0.0);
  EXPECT_EQ(distanceAtFraction(t, 1.5), 11.0);
  EXPECT_EQ(distanceAtFraction(t, NAN), 0.0);
}

// ------------------------------------------------------------------ tangents and headings

TEST(Heading, KnownDirections) {
  EXPECT_DOUBLE_EQ(headingDegrees({0, 1}), 0.0);     // +z
  EXPECT_DOUBLE_EQ(headingDegrees({1, 0}), 90.0);    // +x
  EXPECT_DOUBLE_EQ(headingDegrees({-1, 0}), -90.0);  // -x: range (-180, 180]
  EXPECT_DOUBLE_EQ(headingDegrees({0, -1}), 180.0);  // -z is 180, never -180
  EXPECT_DOUBLE_EQ(headingDegrees({-0.0, -1}), 180.0);
  EXPECT_DOUBLE_EQ(headingDegrees({1, 1}), 45.0);
  EXPECT_DOUBLE_EQ(headingDegrees({-2, -2}), -135.0);
  EXPECT_EQ(headingDegrees({0, 0}), 0.0);
  for (double deg : {-179.0, -90.0, -30.0, 0.0, 12.5, 90.0, 135.0, 180.0}) {
    SCOPED_TRACE(deg);
    EXPECT_NEAR(headingDegrees(groundDirection(deg)), deg, 1e-12);
    EXPECT_NEAR(glm::length(groundDirection(deg)), 1.0, 1e-15);
  }
  expectNear(groundDirection(90), {1, 0}, 1e-15);
}

TEST(Tangent, AlongKnownLines) {
  // +z, then +x, then -x (back over part of it), then -z.
  const Track t =
      make(polylineTrack(std::vector<dvec2>{{0, 0}, {0, 10}, {10, 10}, {4, 10}, {4, 0}}));
  const auto at = [&](double d) { return tangentAt(t, d); };
  EXPECT_DOUBLE_EQ(at(5).headingDeg, 0.0);
  expectNear(at(5).direction, {0, 1}, 1e-15);
  EXPECT_DOUBLE_EQ(at(15).headingDeg, 90.0);
  EXPECT_DOUBLE_EQ(at(23).headingDeg, -90.0);
  expectNear(at(23).direction, {-1, 0}, 1e-15);
  EXPECT_DOUBLE_EQ(at(30).headingDeg, 180.0);
  // A joint takes the outgoing segment; the ends their own segment.
  EXPECT_DOUBLE_EQ(at(10).headingDeg, 90.0);
  EXPECT_DOUBLE_EQ(at(0).headingDeg, 0.0);
  EXPECT_DOUBLE_EQ(at(trackLength(t)).headingDeg, 180.0);
  EXPECT_DOUBLE_EQ(at(-5).headingDeg, 0.0);
  EXPECT_DOUBLE_EQ(at(1e6).headingDeg, 180.0);
}

TEST(Tangent, DiagonalIsUnit) {
  const Track t = bent();
  const TrackTangent g = tangentAt(t, 1.0);
  expectNear(g.direction, {0.6, 0.8}, 1e-15);
  EXPECT_NEAR(g.headingDeg, std::atan2(3.0, 4.0) * 180 / kPi, 1e-12);
}

// ------------------------------------------------------------------ nearest point

TEST(Nearest, OnAnLShapedPolyline) {
  const Track t = ell();
  auto n = nearestOnTrack(t, {5, -3});
  EXPECT_DOUBLE_EQ(n.distance, 5.0);
  expectNear(n.point, {5, 0});
  EXPECT_DOUBLE_EQ(n.offset, 3.0);
  n = nearestOnTrack(t, {12, 5});  // beside the second leg
  EXPECT_DOUBLE_EQ(n.distance, 15.0);
  expectNear(n.point, {10, 5});
  n = nearestOnTrack(t, {13, -4});  // outside the corner: the corner itself
  EXPECT_DOUBLE_EQ(n.distance, 10.0);
  EXPECT_DOUBLE_EQ(n.offset, 5.0);
  n = nearestOnTrack(t, {-2, 1});  // before the start
  EXPECT_EQ(n.distance, 0.0);
  n = nearestOnTrack(t, {11, 30});  // beyond the end
  EXPECT_DOUBLE_EQ(n.distance, 20.0);
  n = nearestOnTrack(t, {7, 0});  // on the track
  EXPECT_DOUBLE_EQ(n.distance, 7.0);
  EXPECT_EQ(n.offset, 0.0);
}

TEST(Nearest, TiesGoToTheFirstAlongTheTrack) {
  const Track t = ell();
  // Inside the corner, 2 from both legs: (8, 0) at distance 8 and (10, 2) at distance 12.
  auto n = nearestOnTrack(t, {8, 2});
  EXPECT_DOUBLE_EQ(n.distance, 8.0);
  EXPECT_DOUBLE_EQ(n.offset, 2.0);
  // A closed square: its start is also its end; the start wins.
  const Track sq = make(polylineTrack(std::vector<dvec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, true));
  EXPECT_EQ(nearestOnTrack(sq, {-1, -1}).distance, 0.0);
}

TEST(Nearest, OnlyAtOrBeyondFrom) {
  const Track t = ell();
  // From 9 on, the first leg offers (9, 0) at sqrt 5; the second (10, 2) at 2.
  auto n = nearestOnTrack(t, {8, 2}, 9.0);
  EXPECT_DOUBLE_EQ(n.distance, 12.0);
  // A point behind `from` comes back as `from` itself.
  n = nearestOnTrack(t, {5, -3}, 7.0);
  EXPECT_EQ(n.distance, 7.0);
  expectNear(n.point, {7, 0});
  // On a closed square, from halfway: the start is found as the end of the lap.
  const Track sq = make(polylineTrack(std::vector<dvec2>{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, true));
  EXPECT_DOUBLE_EQ(nearestOnTrack(sq, {-1, -1}, 8.0).distance, 16.0);
  // From beyond the end: the end.
  EXPECT_DOUBLE_EQ(nearestOnTrack(t, {0, 0}, 50.0).distance, 20.0);
}

// ------------------------------------------------------------------ circle

TEST(Circle, ArcLengthApproachesTwoPiR) {
  const double r = 7.5;
  double lastError = INFINITY;
  for (int n : {8, 16, 72, 360, 5000}) {
    SCOPED_TRACE(n);
    const Track t = make(circleTrack({{3, -2}, r, 0, Turn::Clockwise, 360, n}));
    EXPECT_EQ(t.kind, TrackKind::Circle);
    EXPECT_TRUE(t.closed);
    ASSERT_EQ(t.points.size(), size_t(n) + 1);
    // n chords of 2 r sin(π/n), just short of 2πr.
    EXPECT_NEAR(trackLength(t), 2 * n * r * std::sin(kPi / n), 1e-9);
    const double error = 2 * kPi * r - trackLength(t);
    EXPECT_GT(error, 0.0);
    EXPECT_LT(error, lastError);
    lastError = error;
  }
  EXPECT_LT(lastError, 1e-5);
}

TEST(Circle, PointAtDistanceLandsOnTheCircle) {
  const dvec2 c(10, 20);
  const double r = 4;
  const int n = 72;
  const Track t = make(circleTrack({c, r, 30, Turn::Anticlockwise, 360, n}));
  const double sagitta = r * (1 - std::cos(kPi / n));  // a chord's deepest point
  for (int k = 0; k <= 100; ++k) {
    const double d = trackLength(t) * k / 100;
    const double rho = glm::distance(pointAt(t, d), c);
    EXPECT_LE(rho, r + 1e-12);
    EXPECT_GE(rho, r - sagitta - 1e-12);
  }
  for (const auto& p : t.points) EXPECT_NEAR(glm::distance(p, c), r, 1e-12);
}

TEST(Circle, StartAngleAndDirection) {
  const dvec2 c(1, 1);
  // θ = 0 is +z of the centre; clockwise seen from above turns toward +x first.
  const Track cw = make(circleTrack({c, 2, 0, Turn::Clockwise, 360, 360}));
  expectNear(cw.points.front(), c + dvec2(0, 2), 1e-12);
  expectNear(cw.points[90], c + dvec2(2, 0), 1e-12);
  expectNear(cw.points[180], c + dvec2(0, -2), 1e-12);
  EXPECT_NEAR(tangentAt(cw, 0).headingDeg, 90.5, 1e-9);  // first chord, θ + 90° + half a step
  const Track acw = make(circleTrack({c, 2, 0, Turn::Anticlockwise, 360, 360}));
  expectNear(acw.points[90], c + dvec2(-2, 0), 1e-12);
  EXPECT_NEAR(tangentAt(acw, 0).headingDeg, -90.5, 1e-9);
  const Track east = make(circleTrack({c, 2, 90, Turn::Clockwise, 360, 72}));
  expectNear(east.points.front(), c + dvec2(2, 0), 1e-12);
  EXPECT_EQ(east.points.back(), east.points.front());
}

TEST(Circle, AnArc) {
  const Track t = make(circleTrack({{0, 0}, 10, 0, Turn::Clockwise, 90, 1000}));
  EXPECT_FALSE(t.closed);
  expectNear(t.points.back(), {10, 0}, 1e-12);
  EXPECT_NEAR(trackLength(t), 5 * kPi, 1e-4);
  EXPECT_EQ(t.resolution, 1000);
}

TEST(Circle, DegenerateInputIsAnError) {
  auto zero = circleTrack({{0, 0}, 0.0});
  ASSERT_FALSE(zero);
  EXPECT_NE(zero.error().message.find("radius"), std::string::npos) << zero.error().message;
  EXPECT_FALSE(circleTrack({{0, 0}, -1.0}));
  EXPECT_FALSE(circleTrack({{0, 0}, NAN}));
  EXPECT_FALSE(circleTrack({{0, 0}, INFINITY}));
  EXPECT_FALSE(circleTrack({{NAN, 0}, 1.0}));
  EXPECT_FALSE(circleTrack({{0, 0}, 1.0, 0, Turn::Clockwise, 0.0}));
  EXPECT_FALSE(circleTrack({{0, 0}, 1.0, 0, Turn::Clockwise, 361.0}));
  EXPECT_FALSE(circleTrack({{0, 0}, 1.0, 0, Turn::Clockwise, 360, 2}));
  EXPECT_FALSE(circleTrack({{0, 0}, 1.0, 0, Turn::Clockwise, 360, kMaxCircleResolution + 1}));
  const Track def = make(circleTrack({{0, 0}, 1.0}));
  EXPECT_EQ(def.points.size(), size_t(kDefaultCircleResolution) + 1);
}

// ------------------------------------------------------------------ freehand

TEST(Freehand, UsedAsIsWithoutPauses) {
  const std::vector<dvec2> drawn = {{0, 0}, {0, 0}, {1, 0.5}, {2, 0.7}, {2, 0.7}, {3, 1}};
  const Track t = make(freehandTrack(drawn));
  EXPECT_EQ(t.kind, TrackKind::Freehand);
  EXPECT_EQ(t.points, (std::vector<dvec2>{{0, 0}, {1, 0.5}, {2, 0.7}, {3, 1}}));
  EXPECT_NEAR(trackLength(t), std::hypot(1, 0.5) + std::hypot(1, 0.2) + std::hypot(1, 0.3), 1e-12);
}

TEST(Freehand, DegenerateInputIsAnError) {
  EXPECT_FALSE(freehandTrack({}));
  auto still = freehandTrack(std::vector<dvec2>{{1, 1}, {1, 1}, {1, 1}});
  ASSERT_FALSE(still);
  EXPECT_NE(still.error().message.find("at least 2"), std::string::npos);
  auto nan = freehandTrack(std::vector<dvec2>{{0, 0}, {1, 1}, {NAN, 1}});
  ASSERT_FALSE(nan);
  EXPECT_EQ(nan.error().index, 2u);
}

// ------------------------------------------------------------------ B-spline tracks

const std::vector<dvec2> kWander = {{0, 0}, {30, 10}, {45, 40}, {80, 35}, {90, 0}, {60, -20}};

TEST(SplineTrack, PassesThroughItsPointsAtSegmentStarts) {
  for (bool closed : {false, true}) {
    SCOPED_TRACE(closed);
    const Track t = make(splineTrack(kWander, closed));
    EXPECT_EQ(t.kind, TrackKind::BSpline);
    EXPECT_EQ(t.closed, closed);
    EXPECT_EQ(t.resolution, kDefaultSplineResolution);
    ASSERT_TRUE(t.spline);
    const size_t segs = closed ? kWander.size() : kWander.size() - 1;
    ASSERT_EQ(t.points.size(), segs * 10 + 1);
    for (size_t i = 0; i < kWander.size(); ++i) expectNear(t.points[i * 10], kWander[i]);
    // Through the points, so at least as long as the straight lines through them.
    const Track lines = make(polylineTrack(kWander, closed));
    EXPECT_GT(trackLength(t), trackLength(lines));
    // Each data point is found on the track where its segment starts.
    for (size_t i = 1; i + 1 < kWander.size(); ++i)
      EXPECT_NEAR(nearestOnTrack(t, kWander[i]).distance, t.cumulative[i * 10], 1e-9);
  }
}

TEST(SplineTrack, ResolutionIsPerTrack) {
  const Track coarse = make(splineTrack(kWander, false, 3));
  const Track fine = make(splineTrack(kWander, false, 200));
  EXPECT_EQ(coarse.points.size(), 5u * 3 + 1);
  EXPECT_EQ(fine.points.size(), 5u * 200 + 1);
  EXPECT_LT(trackLength(coarse), trackLength(fine));  // inscribed polylines grow
  EXPECT_FALSE(splineTrack(kWander, false, 0));
  EXPECT_FALSE(splineTrack(kWander, false, kMaxSplineResolution + 1));
}

TEST(SplineTrack, VertexMovesChangeOnlyTheirSegments) {
  const Track base = make(splineTrack(kWander, false));
  const std::vector<VertexMove> moves = {{6, {70, -40}}};
  const Track moved = make(splineTrack(kWander, false, 10, moves));
  EXPECT_EQ(moved.spline->vertices[6], dvec2(70, -40));
  // V6 reaches segments 3 and 4 only: points 0..30 are bit-identical.
  for (size_t k = 0; k <= 30; ++k) EXPECT_EQ(moved.points[k], base.points[k]) << k;
  EXPECT_NE(moved.points[35], base.points[35]);
  EXPECT_NE(moved.points[45], base.points[45]);
}

TEST(SplineTrack, BadMovesNameTheMove) {
  const std::vector<VertexMove> moves = {{1, {0, 1}}, {99, {0, 0}}};
  auto t = splineTrack(kWander, false, 10, moves);
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().index, 1u);
  EXPECT_NE(t.error().message.find("control vertex"), std::string::npos);
  EXPECT_FALSE(splineTrack(std::vector<dvec2>{{0, 0}}, false));
  EXPECT_FALSE(splineTrack(BSpline{}, 10));
}

TEST(SplineTrack, CollapsedSegmentDoesNotBreakQueries) {
  // Moving V2..V5 onto one spot collapses segment 2 to a single point.
  const dvec2 x(50, 20);
  std::vector<VertexMove> moves;
  for (size_t v = 2; v <= 5; ++v) moves.push_back({v, x});
  const Track t = make(splineTrack(kWander, false, 10, moves));
  for (size_t k = 20; k <= 30; ++k) expectNear(t.points[k], x, 1e-12);
  const double d = t.cumulative[25];
  expectNear(pointAt(t, d), x);
  const TrackTangent g = tangentAt(t, d);
  EXPECT_NEAR(glm::length(g.direction), 1.0, 1e-12);
  const TrackTangent next = tangentAt(t, t.cumulative[30]);  // the next real piece
  EXPECT_EQ(g.direction, next.direction);
  expectNear(next.direction, glm::normalize(t.points[31] - t.points[30]), 1e-12);
  EXPECT_NEAR(nearestOnTrack(t, x).offset, 0.0, 1e-12);
}

// ------------------------------------------------------------------ no crash on nothing

TEST(EmptyTrack, QueriesAreSafe) {
  const Track t;
  EXPECT_EQ(trackLength(t), 0.0);
  EXPECT_EQ(distanceAtFraction(t, 0.5), 0.0);
  EXPECT_EQ(pointAt(t, 3.0), dvec2(0, 0));
  EXPECT_EQ(locate(t, 3.0).segment, 0u);
  EXPECT_EQ(tangentAt(t, 3.0).headingDeg, 0.0);
  EXPECT_EQ(nearestOnTrack(t, {1, 1}).distance, 0.0);
}

}  // namespace
}  // namespace ctl
