// Each figure example shows the behaviour its opening comment claims. The example is
// checked and planned as `ctl compile` does (ctl::check + ctl::plan, the stdlib found
// in the source tree) and the claim is asserted on the planned table: numbers, not
// pictures, so the figures stay true while the renderer is built.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/motion/track.h"
#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"

namespace ctl {
namespace {

using table::Row;

struct Example {
  SourceSet sources;
  Diagnostics diags;
  std::optional<Program> program;
  std::optional<table::Table> table;
  std::map<std::string, int> codes;

  int code(const std::string& name) const {
    auto it = codes.find(name);
    if (it == codes.end()) throw std::runtime_error("no object " + name);
    return it->second;
  }
  const Row& at(const std::string& name, int frame) const {
    int c = code(name);
    for (const auto& r : table->rows)
      if (r.frame == frame && r.object == c) return r;
    throw std::runtime_error("no row for " + name + " at frame " + std::to_string(frame));
  }
  double x(const std::string& n, int f) const { return at(n, f).position[0]; }
  double y(const std::string& n, int f) const { return at(n, f).position[1]; }
  double z(const std::string& n, int f) const { return at(n, f).position[2]; }
  // The straight xz step from the previous frame (docs/plot.md: `speed`).
  double step(const std::string& n, int f) const {
    const auto& a = at(n, f - 1).position;
    const auto& b = at(n, f).position;
    return std::hypot(b[0] - a[0], b[2] - a[2]);
  }
  // Distance travelled on the ground since the scene's first frame (`distance`).
  double distance(const std::string& n, int f) const {
    double d = 0;
    for (int k = table->firstFrame + 1; k <= f; ++k) d += step(n, k);
    return d;
  }
  int first() const { return table->firstFrame; }
  int last() const { return table->lastFrame; }
};

std::string messages(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d.all()) out += Diagnostics::render(x) + "\n";
  return out;
}

// Loads examples/<rel>, asserting that it checks and plans without errors.
std::unique_ptr<Example> load(const std::string& rel) {
  auto e = std::make_unique<Example>();
  e->program = check(std::string(CTL_EXAMPLES) + "/" + rel, e->sources, e->diags);
  if (e->program) e->table = plan(*e->program, e->diags);
  if (!e->table) throw std::runtime_error(rel + " does not compile:\n" + messages(e->diags));
  for (const auto& o : e->table->objects) e->codes[o.name] = o.code;
  return e;
}

// The direction a model's +y (its "up") points to in the world at this row, from the
// table's frame transform (docs/table-format.md): H · T · E · (0, 1, 0).
std::array<double, 3> rotate(const std::array<double, 3>& k, double deg,
                             const std::array<double, 3>& v) {
  double t = deg * std::numbers::pi / 180, c = std::cos(t), s = std::sin(t);
  std::array<double, 3> kxv{k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2],
                            k[0] * v[1] - k[1] * v[0]};
  double kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  std::array<double, 3> r{};
  for (int i = 0; i < 3; ++i) r[i] = v[i] * c + kxv[i] * s + k[i] * kv * (1 - c);
  return r;
}
std::array<double, 3> up(const Row& r) {
  auto v = rotate(r.rotationAxis, r.rotation, {0, 1, 0});
  v = rotate({1, 0, 0}, -r.tilt, v);
  return rotate({0, 1, 0}, r.heading, v);
}

// ---------------------------------------------------------------- Figs 3.1, 3.2

TEST(Fig3_1, OpenAndClosedSplinesPassThroughEveryPointAndTheClosedOneComesHome) {
  auto e = load("fig3_1_bspline_tracks.ctl");
  for (const char* name : {"open_track", "closed_track"}) {
    const auto& def = e->program->tracks.at(name);
    std::vector<glm::dvec2> pts;
    for (const auto& p : def.points) pts.push_back({p[0], p[1]});
    auto track = splineTrack(pts, def.closed, def.resolution);
    ASSERT_TRUE(track) << name;
    // Every drawn point is on the curve: the control vertices were solved (§3.2.2).
    for (const auto& p : pts) {
      double nearest = 1e9;
      for (const auto& q : track->points) nearest = std::min(nearest, glm::length(q - p));
      EXPECT_LT(nearest, 1e-9) << name << " misses (" << p.x << ", " << p.y << ")";
    }
  }
  // The closed spline adds the extra segment from the last point back to the first.
  EXPECT_EQ(e->program->tracks.at("closed_track").closed, true);
  // Both start at the first point; the open one ends at the last point, the closed one
  // back where it started.
  for (const char* pac : {"open_pac", "closed_pac"}) {
    EXPECT_NEAR(e->x(pac, 1), -7, 1e-9);
    EXPECT_NEAR(e->z(pac, 1), -6, 1e-9);
  }
  EXPECT_NEAR(e->x("open_pac", 111), 3, 1e-9);
  EXPECT_NEAR(e->z("open_pac", 111), -6, 1e-9);
  EXPECT_NEAR(e->x("closed_pac", 111), -7, 1e-9);
  EXPECT_NEAR(e->z("closed_pac", 111), -6, 1e-9);
  // The closed track is longer by its extra segment, and following its tangent turns
  // pacman once round, clockwise seen from above.
  EXPECT_GT(e->distance("closed_pac", 120), e->distance("open_pac", 120) + 5);
  double turn = e->at("closed_pac", 111).heading - e->at("closed_pac", 1).heading;
  EXPECT_GT(turn, 300);
  EXPECT_LT(turn, 380);
  // He chomps: the three poses in turn.
  EXPECT_EQ(e->at("open_pac", 1).pose, "pac0");
  EXPECT_EQ(e->at("open_pac", 2).pose, "pac1");
  EXPECT_EQ(e->at("open_pac", 3).pose, "pac2");
  EXPECT_EQ(e->at("open_pac", 4).pose, "pac1");
  EXPECT_EQ(e->at("open_pac", 5).pose, "pac0");
}

// ---------------------------------------------------------------- Fig 3.4

TEST(Fig3_4, NineFramesOfAccelerationThenConstantSpeedToThePickedPointThenAHold) {
  auto e = load("fig3_4_motion_segments.ctl");
  for (int f = 3; f <= 10; ++f) EXPECT_GT(e->step("robbie", f), e->step("robbie", f - 1)) << f;
  double v = e->step("robbie", 10);
  // The frame locations of the constant segment are evenly spaced (chords of a curved
  // track are a little shorter than the way along it).
  int holdFrom = 0;
  for (int f = 11; f <= 40; ++f)
    if (e->step("robbie", f) < 1e-12) {
      holdFrom = f - 1;
      break;
    }
  ASSERT_GT(holdFrom, 20);
  for (int f = 11; f <= holdFrom; ++f) EXPECT_NEAR(e->step("robbie", f), v, 0.02 * v) << f;
  // As many whole frames as fit: it stops within one step of the picked point (0, 4).
  EXPECT_LT(std::hypot(e->x("robbie", holdFrom), e->z("robbie", holdFrom) - 4), v);
  // The hold: eight frames without moving.
  for (int f = holdFrom + 1; f <= holdFrom + 8; ++f) EXPECT_EQ(e->step("robbie", f), 0) << f;
}

// ---------------------------------------------------------------- Figs 3.7, 3.9, 3.11

// The table keeps six decimals (docs/table-format.md): a position is within 5e-7 of the
// planned one, so a step (two positions) is within 1e-6 and two steps compared within 2e-6.
constexpr double kStep = 2e-6;
constexpr double kIncrement = 2 * kStep;  // the difference of two steps, against another

// The lanes run along +z from z = -8; the four segments end at frames 21, 36, 51, 66.
double along(const Example& e, const std::string& n, int f) {
  return e.z(n, f) + 8;
}

TEST(Fig3_7, TrigonometricFunctions) {
  auto e = load("fig3_7_trig.ctl");
  // (a) from rest: l(t) = Ls(1 - cos(πt/2)).
  EXPECT_NEAR(along(*e, "trig", 11), 2.5 * (1 - std::cos(std::numbers::pi / 4)), 1e-6);
  EXPECT_NEAR(along(*e, "trig", 21), 2.5, 1e-6);
  // (b) the speed reached, kept.
  double v = e->step("trig", 21);
  for (int f = 22; f <= 36; ++f) EXPECT_NEAR(e->step("trig", f), v, kStep) << f;
  // (c) accelerating again with speed: never slower, no jump at the change-over.
  EXPECT_GT(e->step("trig", 37), v);
  EXPECT_LT(e->step("trig", 37) - v, 0.1 * v);
  for (int f = 38; f <= 51; ++f) EXPECT_GE(e->step("trig", f), e->step("trig", f - 1)) << f;
  EXPECT_NEAR(along(*e, "trig", 51), 2.5 + 15 * v + 6, 16 * kStep);
  // (d) the sine curve ignores the speed carried in: it drops at once.
  EXPECT_LT(e->step("trig", 52), 0.6 * e->step("trig", 51));
  for (int f = 53; f <= 66; ++f) EXPECT_LT(e->step("trig", f), e->step("trig", f - 1)) << f;
  EXPECT_NEAR(along(*e, "trig", 66), 2.5 + 15 * v + 9, 16 * kStep);
  EXPECT_EQ(e->step("trig", 67), 0);
}

TEST(Fig3_9, LawOfConstantAccelerationInterchangesSmoothlyAndFallsBackForTheDeceleration) {
  auto e = load("fig3_9_law.ctl");
  // (a) from rest, s = at²/2: a quarter of the distance at half the time.
  EXPECT_NEAR(along(*e, "law", 11), 2.5 / 4, 1e-6);
  EXPECT_NEAR(along(*e, "law", 21), 2.5, 1e-6);
  // Constant acceleration: equal increments of speed.
  double a = e->step("law", 3) - e->step("law", 2);
  for (int f = 3; f <= 21; ++f)
    EXPECT_NEAR(e->step("law", f) - e->step("law", f - 1), a, kIncrement) << f;
  double v = e->step("law", 21);
  for (int f = 22; f <= 36; ++f) EXPECT_NEAR(e->step("law", f), v, kStep) << f;
  // (c) takes the speed carried in: the first increment is no bigger than the others.
  double ac = e->step("law", 38) - e->step("law", 37);
  EXPECT_GT(ac, 0);
  EXPECT_LE(e->step("law", 37) - v, ac + 1e-9);
  for (int f = 38; f <= 51; ++f)
    EXPECT_NEAR(e->step("law", f) - e->step("law", f - 1), ac, kIncrement) << f;
  // (d) rejected (the law would reverse it): the sine curve, Ls·sin(πt/2), is used.
  double d51 = along(*e, "law", 51);
  for (int k = 1; k <= 15; ++k)
    EXPECT_NEAR(along(*e, "law", 51 + k) - d51, 3 * std::sin(std::numbers::pi / 2 * k / 15), 1e-6)
        << k;
}

TEST(Fig3_11, TheMethodsCompared) {
  auto e = load("fig3_11_methods_compared.ctl");
  // Acceleration from rest: the same distance in the same time, different final speeds
  // (the law's higher).
  for (const char* n : {"trig", "law", "arithmetic"}) EXPECT_NEAR(along(*e, n, 21), 2.5, 1e-6) << n;
  EXPECT_GT(e->step("law", 21), e->step("trig", 21) * 1.1);
  // The arithmetic progression is "not really any different" from the law.
  double total = along(*e, "law", 72);
  for (int f = 1; f <= 72; ++f)
    EXPECT_LT(std::abs(along(*e, "arithmetic", f) - along(*e, "law", f)), 0.03 * total) << f;
  // Every method decelerates with the sine curve in (d): the same steps.
  for (int f = 52; f <= 66; ++f) {
    EXPECT_NEAR(e->step("law", f), e->step("trig", f), kStep) << f;
    EXPECT_NEAR(e->step("arithmetic", f), e->step("trig", f), kStep) << f;
  }
  // All come to rest at frame 66.
  for (const char* n : {"trig", "law", "arithmetic"}) {
    EXPECT_GT(e->step(n, 66), 0) << n;
    EXPECT_EQ(e->step(n, 67), 0) << n;
  }
}

// ---------------------------------------------------------------- Figs 3.12, 3.15

TEST(Fig3_12, MethodADoublingTheMassHalvesTheDistance) {
  auto e = load("fig3_12_mass_method_a.ctl");
  // 160 units in 30 frames for unit mass: 8 for mass 20, 4 for mass 40, both curves.
  EXPECT_NEAR(e->distance("trig_20", 31), 8, 1e-6);
  EXPECT_NEAR(e->distance("trig_40", 31), 4, 1e-6);
  EXPECT_NEAR(e->distance("law_20", 31), 8, 1e-6);
  EXPECT_NEAR(e->distance("law_40", 31), 4, 1e-6);
  for (int f = 2; f <= 45; ++f) {
    EXPECT_NEAR(e->distance("trig_40", f), e->distance("trig_20", f) / 2, 1e-6) << f;
    EXPECT_NEAR(e->distance("law_40", f), e->distance("law_20", f) / 2, 1e-6) << f;
  }
  // The two curves differ on the way: the law is s = at²/2.
  EXPECT_NEAR(e->distance("law_20", 16), 8.0 / 4, 1e-6);
  EXPECT_NEAR(e->distance("trig_20", 16), 8 * (1 - std::cos(std::numbers::pi / 4)), 1e-6);
}

TEST(Fig3_15, MethodBStartsSlowerReachesAGreaterSpeedAndHalvesTheDistanceToo) {
  auto e = load("fig3_15_mass_compared.ctl");
  // The same final distance with either method: 120/20 = 6 and 120/40 = 3.
  EXPECT_NEAR(e->distance("a_20", 31), 6, 1e-6);
  EXPECT_NEAR(e->distance("a_40", 31), 3, 1e-6);
  EXPECT_NEAR(e->distance("b_20", 31), 6, 0.02 * 6);
  EXPECT_NEAR(e->distance("b_40", 31), 3, 0.02 * 3);
  // Method B overcomes its inertia first: behind method A until late in the segment.
  for (int f = 2; f <= 20; ++f) EXPECT_LT(e->distance("b_20", f), e->distance("a_20", f)) << f;
  // …and so covers the same distance with a greater final speed, kept after it.
  EXPECT_GT(e->step("b_20", 31), e->step("a_20", 31));
  EXPECT_GT(e->distance("b_20", 46) - e->distance("b_20", 31),
            e->distance("a_20", 46) - e->distance("a_20", 31));
  // "in both cases the total distance covered appears to be halved as the mass doubles"
  EXPECT_NEAR(e->distance("b_40", 31) / e->distance("b_20", 31), 0.5, 0.01);
}

// ---------------------------------------------------------------- Fig 5.1

TEST(Fig5_1, HeavierDucksFallBehindLighterOnes) {
  auto e = load("fig5_1_ducks.ctl");
  for (int f = 3; f <= 50; ++f) {
    EXPECT_GT(e->distance("little", f), e->distance("middle", f)) << f;
    EXPECT_GT(e->distance("middle", f), e->distance("big", f)) << f;
  }
  // A slow start (overcoming inertia), then about half the distance per doubled mass.
  EXPECT_LT(e->distance("little", 6), 0.01 * e->distance("little", 41));
  EXPECT_NEAR(e->distance("little", 41), 10, 0.3);
  EXPECT_NEAR(e->distance("middle", 41) / e->distance("little", 41), 0.5, 0.02);
  EXPECT_NEAR(e->distance("big", 41) / e->distance("middle", 41), 0.5, 0.02);
}

// ---------------------------------------------------------------- Figs 5.2, 5.3

TEST(Fig5_2, TheWindBlownPathDriftsDownwindFurtherEveryFrame) {
  auto e = load("fig5_2_wind_path.ctl");
  double last = 0;
  for (int f = 2; f <= 30; ++f) {
    EXPECT_NEAR(e->x("ghost", f), 5, 1e-12) << "the immune ghost keeps to the track, frame " << f;
    EXPECT_NEAR(e->z("blown", f), e->z("ghost", f), 1e-12) << f;  // blown across the track only
    double drift = e->x("ghost", f) - e->x("blown", f);           // toward -x: downwind
    EXPECT_GT(drift, last) << f;
    last = drift;
  }
  // s = at²/2 with a = 0.01·S/m = 0.01·31/25.
  EXPECT_NEAR(last, 0.01 * 31 / 25 * 29 * 29 / 2, 1e-6);
  // It leans downwind by S/m = 1.24deg, reached over 2(13 - 5) = 16 frames.
  EXPECT_NEAR(e->at("blown", 17).rotation, 1.24, 1e-6);
  EXPECT_LT(up(e->at("blown", 20))[0], 0);
  EXPECT_EQ(e->at("ghost", 20).rotation, 0);
}

TEST(Fig5_3, TheClownLeansAndDriftsInTheGustThenStraightensUp) {
  auto e = load("fig5_3_clown_wind.ctl");
  double tilt = 63.0 / 12;
  for (int f = 1; f <= 5; ++f) {
    EXPECT_EQ(e->at("coco", f).rotation, 0) << f;
    EXPECT_EQ(e->x("coco", f), 5) << f;
  }
  for (int f = 6; f <= 17; ++f)
    EXPECT_GT(e->at("coco", f).rotation, e->at("coco", f - 1).rotation) << f;
  EXPECT_NEAR(e->at("coco", 17).rotation, tilt, 1e-6);
  EXPECT_LT(up(e->at("coco", 17))[0], -std::sin(tilt * std::numbers::pi / 180) + 1e-9);
  for (int f = 6; f <= 20; ++f) {
    EXPECT_LT(e->x("coco", f), e->x("coco", f - 1)) << f;
    EXPECT_NEAR(e->z("coco", f), 2, 1e-9) << f;
  }
  // After the gust he stays where he was blown and eases back upright.
  for (int f = 21; f <= 40; ++f) EXPECT_EQ(e->x("coco", f), e->x("coco", 20)) << f;
  EXPECT_GT(5 - e->x("coco", 20), 5);  // blown more than 5 units
  EXPECT_EQ(e->at("coco", 33).rotation, 0);
}

// ---------------------------------------------------------------- Fig 5.4

TEST(Fig5_4, TheToysTiltAlternatesSignWithDecayingAmplitude) {
  auto e = load("fig5_4_toy_stagger.ctl");
  auto tilt = [&](int f) {
    const auto& r = e->at("toy", f);
    return r.rotation * r.rotationAxis[2];  // about the model's z axis
  };
  for (int f = 1; f < 10; ++f) EXPECT_EQ(tilt(f), 0) << f;
  EXPECT_NEAR(tilt(10), 25, 1e-9);
  // The extremes: local maxima of |tilt|.
  std::vector<std::pair<int, double>> extremes{{10, tilt(10)}};
  for (int f = 11; f < 50; ++f)
    if (std::abs(tilt(f)) > 1e-9 && std::abs(tilt(f)) >= std::abs(tilt(f - 1)) &&
        std::abs(tilt(f)) > std::abs(tilt(f + 1)))
      extremes.push_back({f, tilt(f)});
  ASSERT_EQ(extremes.size(), 4u);
  const double want[] = {25, -18.75, 12.5, -6.25};  // alternating sides, linear decay
  for (size_t i = 0; i < 4; ++i) EXPECT_NEAR(extremes[i].second, want[i], 1e-6) << i;
  // Each swing takes fewer frames than the one before.
  for (size_t i = 2; i < 4; ++i)
    EXPECT_LE(extremes[i].first - extremes[i - 1].first,
              extremes[i - 1].first - extremes[i - 2].first)
        << i;
  // Snap: it leaves an extreme slowly (the acceleration function).
  EXPECT_LT(std::abs(tilt(10) - tilt(11)), std::abs(tilt(11) - tilt(12)));
  for (int f = 50; f <= 60; ++f) EXPECT_EQ(tilt(f), 0) << f;
}

// ---------------------------------------------------------------- Figs 5.5, 5.6

TEST(Fig5_5, FallingFasterEveryFrameThenACrashIntoTheGround) {
  auto e = load("fig5_5_fall.ctl");
  double g = 20.0 / (25 * 25);  // 20 units per s² at 25 fps
  for (int t = 0; t <= 19; ++t) EXPECT_NEAR(e->y("dropped", 5 + t), 6 - g * t * t / 2, 1e-9) << t;
  int impact = 0;
  for (int f = 6; f <= 45; ++f)
    if (e->y("dropped", f) == 0) {
      impact = f;
      break;
    }
  ASSERT_GT(impact, 0);
  auto fall = [&](int f) { return e->y("dropped", f - 1) - e->y("dropped", f); };
  for (int f = 7; f < impact; ++f) EXPECT_GT(fall(f), fall(f - 1)) << f;
  EXPECT_LT(fall(impact), fall(impact - 1));  // the last step is shorter: the crash
  for (int f = impact; f <= 45; ++f) EXPECT_EQ(e->y("dropped", f), 0) << f;
  // The camera shakes from the impact and is steady again by frame 33.
  EXPECT_GT(std::abs(e->at("front", impact).rotation), 1);
  EXPECT_EQ(e->at("front", 34).rotation, 0);
  EXPECT_EQ(e->at("front", impact - 1).rotation, 0);
}

TEST(Fig5_6, AirResistanceHalfMovesHalfAsFar) {
  auto e = load("fig5_6_air_resistance.ctl");
  double g = 20.0 / (25 * 25), peak = 0;
  for (int f = 1; f <= 45; ++f) {
    EXPECT_NEAR(e->y("right", f), 0.5 * e->y("left", f), 1e-9) << f;
    peak = std::max(peak, e->y("left", f));
  }
  EXPECT_NEAR(peak, g * 36 * 36 / 8, 1e-9);  // the throw's peak: gT²/8 at mid flight
  EXPECT_GT(e->y("left", 22), e->y("left", 5));
  EXPECT_EQ(e->y("left", 40), 0);
  EXPECT_EQ(e->y("right", 40), 0);
}

// ---------------------------------------------------------------- Fig 5.10

TEST(Fig5_10, TheProcessionFollowsInFileAndOneRobotBreaksOut) {
  auto e = load("procession.ctl");
  auto same = [&](const char* a, int fa, const char* b, int fb) {
    EXPECT_NEAR(e->x(a, fa), e->x(b, fb), 1e-12) << a << " " << fa << " / " << b << " " << fb;
    EXPECT_NEAR(e->z(a, fa), e->z(b, fb), 1e-12) << a << " " << fa << " / " << b << " " << fb;
  };
  for (int f = 11; f <= 100; ++f) same("blue", f, "chief", f - 10);
  for (int f = 11; f <= 100; ++f) same("green", f, "blue", f - 10);
  for (int f = 21; f <= 100; ++f) same("purple", f, "green", f - 20);  // the gap
  for (int f = 11; f <= 100; ++f) same("white", f, "purple", f - 10);
  // Each comes into the scene when its turn comes, never on top of another.
  EXPECT_FALSE(e->at("blue", 10).visible);
  EXPECT_TRUE(e->at("blue", 11).visible);
  EXPECT_FALSE(e->at("white", 50).visible);
  // The rusher waits in line, then goes in through the door (z = 18) before the chief.
  EXPECT_EQ(e->step("rusher", 31), 0);
  EXPECT_GT(e->step("rusher", 33), 0);
  auto through = [&](const char* n) {
    for (int f = 1; f <= 100; ++f)
      if (e->z(n, f) > 18) return f;
    return 1000;
  };
  EXPECT_LT(through("rusher"), through("chief"));
  EXPECT_LT(through("chief"), 100);
  // Everyone faces where it goes.
  EXPECT_NEAR(
      e->at("chief", 50).heading,
      std::atan2(e->x("chief", 51) - e->x("chief", 50), e->z("chief", 51) - e->z("chief", 50)) *
          180 / std::numbers::pi,
      3);
}

// ---------------------------------------------------------------- Hit the Show, MAC!

const table::ColourOverride* colour(const Row& r, const std::string& material) {
  for (const auto& c : r.colours)
    if (c.material == material) return &c;
  return nullptr;
}

// The heading (degrees, mod 360) from one object's location toward another's.
double bearing(const Example& e, const std::string& from, const std::string& to, int f) {
  return std::atan2(e.x(to, f) - e.x(from, f), e.z(to, f) - e.z(from, f)) * 180 / std::numbers::pi;
}
double angleDiff(double a, double b) {
  double d = std::fmod(a - b, 360.0);
  if (d > 180) d -= 360;
  if (d < -180) d += 360;
  return std::abs(d);
}

TEST(HitTheShow, TheRoom) {
  auto e = load("hit-the-show/room.ctl");
  EXPECT_EQ(e->first(), 1);
  EXPECT_EQ(e->last(), 240);
  // The alarm flashes: dark before frame 20, then on and off six times.
  for (int f = 1; f < 20; ++f) EXPECT_EQ(e->at("alarm", f).intensity, 0) << f;
  int flashes = 0;
  for (int f = 20; f <= 60; ++f)
    if (e->at("alarm", f).intensity == 1 && e->at("alarm", f - 1).intensity < 1) ++flashes;
  EXPECT_EQ(flashes, 6);
  EXPECT_EQ(e->at("alarm", 60).intensity, 0);
  ASSERT_TRUE(colour(e->at("bell", 21), "lamp"));
  EXPECT_GT(colour(e->at("bell", 21), "lamp")->rgb[0], colour(e->at("bell", 24), "lamp")->rgb[0]);
  // Activation: dormant bodies, sunk heads, black eyes; then wheels out, heads up,
  // white eyes.
  for (const char* r : {"chief", "green", "blue"}) {
    std::string head = std::string(r) + "_head";
    EXPECT_EQ(e->at(r, 1).pose, "torso_dormant") << r;
    EXPECT_NEAR(e->y(head, 1), 0.9, 1e-12) << r;
    ASSERT_TRUE(colour(e->at(head, 1), "cornea")) << r;
    EXPECT_EQ(colour(e->at(head, 1), "cornea")->rgb[0], 0) << r;
    EXPECT_NEAR(e->y(head, 70), 1.5, 1e-12) << r;
    EXPECT_EQ(colour(e->at(head, 70), "cornea")->rgb[0], 1) << r;
  }
  EXPECT_EQ(e->at("chief", 43).pose, "torso_active");
  // The head rises with the faired curve: halfway at the middle of its key.
  EXPECT_NEAR(e->y("chief_head", 40), 0.9 + 0.6 * 0.5, 1e-9);
  // The inspection: the chief's head is on its body and looks at each robot in turn.
  for (int f : {80, 120, 150}) {
    EXPECT_NEAR(e->x("chief_head", f), e->x("chief", f), 1e-12) << f;
    EXPECT_NEAR(e->z("chief_head", f), e->z("chief", f), 1e-12) << f;
  }
  EXPECT_LT(angleDiff(e->at("chief_head", 100).heading, bearing(*e, "chief_head", "yellow", 100)),
            1e-6);
  EXPECT_LT(angleDiff(e->at("chief_head", 150).heading, bearing(*e, "chief_head", "blue", 150)),
            1e-6);
  // The chief's path is double framed: each planned location is held for two frames.
  int pairs = 0, moves = 0;
  for (int f = 78; f <= 140; ++f)
    if (e->step("chief", f) > 0) {
      ++moves;
      if (e->step("chief", f + 1) == 0) ++pairs;
    }
  EXPECT_GT(moves, 10);
  EXPECT_EQ(pairs, moves);
  // The blue robot topples (faster and faster) and crashes at frame 156; his head falls
  // off onto the floor; the ground shakes; he is up again by frame 198.
  EXPECT_EQ(e->at("blue", 147).tilt, 0);
  EXPECT_GT(e->at("blue", 154).tilt - e->at("blue", 153).tilt,
            e->at("blue", 150).tilt - e->at("blue", 149).tilt);
  EXPECT_NEAR(e->at("blue", 156).tilt, 85, 1e-9);
  EXPECT_EQ(e->y("blue_head", 170), 0);
  EXPECT_GT(e->z("blue_head", 170), 8.5);
  EXPECT_GT(std::abs(e->at("dismay", 157).rotation), 1);
  EXPECT_EQ(e->at("dismay", 166).rotation, 0);
  EXPECT_NEAR(e->at("blue", 198).tilt, 0, 1e-9);
  EXPECT_FALSE(e->at("blue_head", 199).visible);
  EXPECT_TRUE(e->at("blue_head_askew", 199).visible);
  // Dismay: the chief shakes his head (a stagger about y), then looks at the monitor.
  EXPECT_GT(std::abs(e->at("chief_head", 160).rotation), 10);
  EXPECT_NEAR(e->at("chief_head", 160).rotationAxis[1], 1, 1e-9);
  EXPECT_LT(angleDiff(e->at("chief_head", 180).heading, bearing(*e, "chief_head", "monitor", 180)),
            5);
  // The advert: the screen's poses run while it is on, and it lights up.
  EXPECT_EQ(e->at("monitor", 180).pose, "room_monitor_off");
  EXPECT_EQ(e->at("monitor", 181).pose, "room_advert_1");
  EXPECT_EQ(e->at("monitor", 184).pose, "room_advert_2");
  EXPECT_EQ(e->at("monitor", 187).pose, "room_advert_3");
  EXPECT_GT(colour(e->at("monitor", 190), "screen_glow")->rgb[1], 0.99);
  // The exit: everyone is on the move by the end, the blue robot wobbling.
  for (const char* r : {"chief", "green", "yellow", "orange", "purple", "white", "blue"})
    EXPECT_GT(e->distance(r, 240) - e->distance(r, 200), 0.5) << r;
  EXPECT_GT(std::abs(e->at("blue", 230).rotation), 1);
  // Shots switch cameras: six shots over five cameras, covering every frame.
  const auto& shots = e->table->shots;
  ASSERT_EQ(shots.size(), 6u);
  EXPECT_EQ(shots.front().first, 1);
  EXPECT_EQ(shots.back().last, 240);
  for (size_t i = 1; i < shots.size(); ++i) {
    EXPECT_EQ(shots[i].first, shots[i - 1].last + 1);
    EXPECT_NE(shots[i].camera, shots[i - 1].camera);
  }
}

TEST(HitTheShow, TheDome) {
  auto e = load("hit-the-show/alien.ctl");
  EXPECT_EQ(e->last() - e->first() + 1, 180);  // with the room's 240: the thesis' 420
  // The procession: one path, a lag each, a gap where the rusher was.
  for (int f = 30; f <= 120; ++f) {
    EXPECT_NEAR(e->z("green", f), e->z("chief", f - 7), 1e-12) << f;
    EXPECT_NEAR(e->z("orange", f), e->z("green", f - 14), 1e-12) << f;
    EXPECT_NEAR(e->z("white", f), e->z("purple", f - 7), 1e-12) << f;
  }
  auto inside = [&](const char* n) {
    for (int f = 1; f <= 180; ++f)
      if (e->z(n, f) > 19) return f;
    return 1000;
  };
  EXPECT_LT(inside("rusher"), inside("chief"));
  // Inside the dome they are no longer rendered.
  for (const char* n : {"chief", "green", "rusher", "orange", "purple", "white", "coco"}) {
    int last = 0;
    for (int f = 1; f <= 180; ++f)
      if (e->at(n, f).visible) last = f;
    EXPECT_GT(e->z(n, last), 22) << n;
  }
  // The ducks: heavier behind.
  EXPECT_GT(e->distance("little", 180), e->distance("middle", 180));
  EXPECT_GT(e->distance("middle", 180), e->distance("big", 180));
  // The dishes keep turning.
  EXPECT_NEAR(e->at("dish_1", 180).heading - e->at("dish_1", 1).heading, 360, 1e-6);
  EXPECT_NEAR(e->at("dish_2", 180).heading - e->at("dish_2", 1).heading, -360, 1e-6);
  // The faulty robot arrives after the others are in, wobbling, his head askew.
  EXPECT_GT(std::abs(e->at("blue", 110).rotation), 1);
  EXPECT_NEAR(e->at("blue_head", 120).tilt, 18, 1e-12);
  // The robots leave for home and pass close by him; he is knocked over as the chief
  // passes, tries to get up and fails.
  double closest = 1e9;
  int when = 0;
  for (int f = 128; f <= 180; ++f) {
    double d =
        std::hypot(e->x("chief_out", f) - e->x("blue", f), e->z("chief_out", f) - e->z("blue", f));
    if (d < closest) closest = d, when = f;
  }
  EXPECT_LT(closest, 1.8);
  EXPECT_GE(when, 158);
  EXPECT_LE(when, 164);
  EXPECT_EQ(e->at("blue", 158).tilt, 0);
  EXPECT_NEAR(e->at("blue", 164).tilt, 85, 1e-9);
  EXPECT_NEAR(e->at("blue", 170).tilt, 55, 1e-9);
  EXPECT_NEAR(e->at("blue", 180).tilt, 85, 1e-9);
  EXPECT_GT(std::abs(e->at("late_cam", 165).rotation), 0.5);
  // His head comes off, lands on the ground and turns to look at the camera.
  EXPECT_FALSE(e->at("blue_head", 158).visible);
  EXPECT_TRUE(e->at("blue_head_off", 158).visible);
  EXPECT_EQ(e->y("blue_head_off", 180), 0);
  EXPECT_LT(
      angleDiff(e->at("blue_head_off", 180).heading, bearing(*e, "blue_head_off", "appeal", 180)),
      1e-6);
  // The fade-out.
  EXPECT_GT(e->at("sun", 169).intensity, 0.79);
  EXPECT_EQ(e->at("sun", 180).intensity, 0);
  EXPECT_EQ(e->at("glow", 180).intensity, 0);
  EXPECT_EQ(e->table->shots.back().camera, "appeal");
}

}  // namespace
}  // namespace ctl
