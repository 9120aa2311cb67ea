// The planner end to end on small scripts: closed-form values of keys and helpers at known
// frames (SPEC §7, §8), and the provenance `ctl status` prints.
#include "compiler/plan/plan.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "compiler/motion/stagger.h"
#include "compiler/motion/verifier.h"
#include "compiler/sema/check.h"

namespace ctl {
namespace {

const char* kBall = R"(
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
)";

struct Compiled {
  SourceSet sources;
  Diagnostics diags;
  Provenance provenance;
  std::optional<table::Table> table;
  const table::Row& row(int frame, int object) const {
    for (const auto& r : table->rows)
      if (r.frame == frame && r.object == object) return r;
    throw std::runtime_error("no such row");
  }
};

std::unique_ptr<Compiled> compile(const std::string& script) {
  auto c = std::make_unique<Compiled>();
  auto program = checkText("test.ctl", std::string(kBall) + script, c->sources, c->diags);
  if (program) c->table = plan(*program, c->diags, &c->provenance);
  return c;
}

std::string messages(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d.all()) out += x.message + "\n";
  return out;
}

TEST(Plan, KeysAtKnownFrames) {
  auto c = compile(R"(
scene "k" { start 1; end 12 }
cast b = ball {
  height 2 linear frames 1..5
  height 0 faired frames 8..10
}
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  double want[] = {0, 0.5, 1, 1.5, 2, 2, 2, 2, 1, 0, 0, 0};  // held between, faired 8..10
  for (int f = 1; f <= 12; ++f) EXPECT_NEAR(c->row(f, 1).position[1], want[f - 1], 1e-12) << f;
  const Origin* o = c->provenance.find(1, "height", 9);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->source, Source::Interpolated);
  EXPECT_EQ(o->start, Start::Preceding);  // SPEC §7: the nearest preceding keyed frame
  EXPECT_EQ(o->startFrame, 5);
  EXPECT_EQ(c->provenance.find(1, "height", 6)->source, Source::Held);
  EXPECT_EQ(c->provenance.find(1, "height", 10)->source, Source::Keyed);
}

TEST(Plan, ALaterKeyStartsFromTheExistingValue) {
  auto c = compile(R"(
scene "k" { start 1; end 9 }
camera cam { lens 20deg; zoom 60deg linear frames 1..9; zoom 40deg linear frames 5..9 }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  EXPECT_NEAR(c->row(5, 1).zoom, 40, 1e-12);  // 20 + 40·4/8 = 40 already: it stays at 40
  EXPECT_NEAR(c->row(9, 1).zoom, 40, 1e-12);
  EXPECT_EQ(c->provenance.find(1, "zoom", 6)->start, Start::Existing);
  ASSERT_FALSE(c->diags.all().empty());
  EXPECT_EQ(c->diags.all()[0].code, "overlapping-keys");
}

TEST(Plan, FallFromRestStopsAtTheGroundWithAShorterLastStep) {
  auto c = compile(R"(
scene "k" { start 1; end 10; set s }
set s { ground 0 }
cast b = ball { at (0, 200, 0); height 0 gravity frames 1..10 }
cast f = ball { at (0, 200, 0); air_resistance 0.5; height 0 gravity frames 1..10 }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  // s = ut + at²/2, u = 0, g = 10: 200 − 5t² until the ground.
  for (int t = 0; t <= 6; ++t) EXPECT_NEAR(c->row(1 + t, 1).position[1], 200 - 5.0 * t * t, 1e-12);
  EXPECT_EQ(c->row(8, 1).position[1], 0);  // the crash: 20 → 0, shorter than 75 → 20
  EXPECT_LT(20.0, 75.0 - 20.0);
  EXPECT_EQ(c->row(10, 1).position[1], 0);  // residual frames: held on the ground
  EXPECT_EQ(c->provenance.find(1, "height", 10)->source, Source::Held);
  // ar = 0.5 halves the displacement (§5.3.4).
  for (int t = 0; t <= 6; ++t)
    EXPECT_NEAR(200 - c->row(1 + t, 2).position[1], (200 - c->row(1 + t, 1).position[1]) / 2,
                1e-12);
}

TEST(Plan, HeadingPointTrackAndTangent) {
  auto c = compile(R"(
scene "k" { start 1; end 5 }
cast runner = ball { heading tangent offset 10deg frames 1..5 }
track diag = polyline (0, 0) (10, 10)
path runner on diag {
  constant 4 frames for 4 nowarn constant_from_rest
}
camera a { at (0, 1, -10); heading point (10, -10) frames 1..5 }
camera b { at (0, 1, -10); heading track runner frames 1..5 }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  for (int f = 1; f <= 5; ++f) {
    EXPECT_NEAR(c->row(f, 1).heading, 45 + 10, 1e-9);  // the tangent of (1, 1) is 45°
    EXPECT_NEAR(c->row(f, 2).heading, 90, 1e-9);       // a point at +x of the camera
    const auto& p = c->row(f, 1).position;
    // The table holds 6 decimals (table::canonical): a value computed from rounded
    // positions, or an irrational one, is within the rounding of its last digit.
    double want = std::atan2(p[0], p[2] + 10) * 180 / std::numbers::pi;
    EXPECT_NEAR(c->row(f, 3).heading, want, 1e-5) << f;
  }
  EXPECT_NEAR(c->row(5, 1).position[0], 4 / std::sqrt(2.0), 5e-7);
}

TEST(Plan, WindMovesMass25AtForce5NotAt4) {
  for (int force : {4, 5}) {
    auto c = compile(fmt::format(R"(
scene "k" {{ start 1; end 11 }}
cast b = ball {{ mass 25 }}
wind force {} from 90deg
)",
                                 force));
    ASSERT_TRUE(c->table) << messages(c->diags);
    double x = c->row(11, 1).position[0];
    if (force == 4) {
      EXPECT_EQ(x, 0);  // S = 15 < 25: no noticeable effect
      EXPECT_EQ(c->row(11, 1).rotation, 0);
    } else {
      // S = 31: a = 0.01·31/25 downwind (toward −x), s = at²/2 after 10 frames.
      EXPECT_NEAR(x, -0.5 * 0.01 * 31 / 25 * 100, 1e-12);
      // Tilt k·S/m = 1.24° reached after 2(13 − 5) = 16 frames, faired.
      EXPECT_GT(std::fabs(c->row(11, 1).rotation), 0);
      EXPECT_LT(std::fabs(c->row(11, 1).rotation), 1.24);
    }
  }
}

// §5.4.4: on twos, but the last frame of a path (or of a scene) is always computed, so a path
// with an odd number of steps still arrives at its end instead of one step short.
TEST(Plan, DoubleFramingArrivesWhenTheLastFrameWouldBeHeld) {
  const char* kLine = R"(
track line = polyline (0, 0) (10, 0)
cast b = ball
)";
  // Five steps of 1 from rest: frames 1..6 at 0, 1, 2, 3, 4, 5 single framed.
  auto c = compile(std::string(R"(scene "k" { start 1; end 8 })") + kLine + R"(
path b on line { double_framing; constant 5 frames for 5 nowarn constant_from_rest }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  double want[] = {0, 0, 2, 2, 4, 5, 5, 5};
  for (int f = 1; f <= 8; ++f) EXPECT_NEAR(c->row(f, 1).position[0], want[f - 1], 1e-12) << f;

  // The whole scene on twos, its end the path's end (frame 6, a held frame).
  c = compile(std::string(R"(scene "k" { start 1; double_framing })") + kLine + R"(
path b on line { constant 5 frames for 5 nowarn constant_from_rest }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  ASSERT_EQ(c->table->lastFrame, 6);
  for (int f = 1; f <= 6; ++f) EXPECT_NEAR(c->row(f, 1).position[0], want[f - 1], 1e-12) << f;
}

// §5.4.3 (iv): a follower is not on the stage before its lag has run out, unless its own cue
// keeps it in view, waiting at the start of the track; a camera has nowhere else to be.
TEST(Plan, FollowersComeOnWhenTheirLagRunsOut) {
  auto c = compile(R"(
scene "k" { start 1; end 10 }
track line = polyline (0, 0) (10, 0)
cast lead = ball
cast next = ball
cast head = ball
cast waiter = ball { cue 1 }
camera rider
path lead on line { constant 5 frames for 5 nowarn constant_from_rest }
path next follows lead lag 3 frames
path head follows next
path waiter follows lead lag 6 frames
path rider follows lead lag 3 frames
collisions warn
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  for (int f = 1; f <= 10; ++f) {
    EXPECT_TRUE(c->row(f, 1).visible) << f;
    EXPECT_EQ(c->row(f, 2).visible, f >= 4) << f;  // lead's start + 3
    EXPECT_EQ(c->row(f, 3).visible, f >= 4) << f;  // lag 0 behind next: with next
    EXPECT_TRUE(c->row(f, 4).visible) << f;        // cued: waits in view
    double lagged = std::clamp(f - 4, 0, 5);       // the leader's x, 3 frames later
    EXPECT_NEAR(c->row(f, 2).position[0], lagged, 1e-12) << f;
    EXPECT_NEAR(c->row(f, 5).position[0], lagged, 1e-12) << f;
    EXPECT_NEAR(c->row(f, 4).position[0], std::clamp(f - 7, 0, 5), 1e-12) << f;
  }
  const Origin* o = c->provenance.find(2, "visible", 3);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->source, Source::Computed);
  EXPECT_NE(o->detail.find("frame 4"), std::string::npos) << o->detail;
  // Off stage, next does not collide with lead at the start of the track (only where they
  // both end, frames 9..10); waiter, cued, does.
  std::string all = messages(c->diags);
  EXPECT_NE(all.find("'lead' and 'next' may collide at frames 9..10"), std::string::npos) << all;
  EXPECT_EQ(all.find("'lead' and 'next' may collide at frames 1."), std::string::npos) << all;
  EXPECT_NE(all.find("'lead' and 'waiter' may collide at frames 1..1"), std::string::npos) << all;
}

// §5.4.3 (iii): a cast member's bounding sphere sits on its model's geometry, wherever the
// model is drawn from its origin, and turns with the member.
TEST(Plan, CollisionSpheresSitOnTheGeometry) {
  auto c = compile(R"(
scene "k" { start 1; end 2 }
model aside {
  primitive s = sphere { center (5, 0, 0); scale 0.5 }
  display s made_of red
}
cast off = aside
cast near = ball { at (5, 0, 0.6) }
cast far = ball { at (-5, 0, 0) }
cast turned = aside { at (0, 0, 20); heading 180deg }
cast behind = ball { at (-5, 0, 20) }
cast ahead = ball { at (5, 0, 20) }
collisions warn
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  std::string all = messages(c->diags);
  EXPECT_NE(all.find("'off' and 'near' may collide"), std::string::npos) << all;
  EXPECT_NE(all.find("'turned' and 'behind' may collide"), std::string::npos) << all;
  EXPECT_EQ(all.find("'off' and 'far'"), std::string::npos) << all;
  EXPECT_EQ(all.find("'turned' and 'ahead'"), std::string::npos) << all;
}

// SPEC §12: the wind's drift scale is a setting of the wind statement, with its unit; per s²
// is converted with the scene's fps. Without it the default 0.01 per frame² applies.
TEST(Plan, WindScaleIsWrittenWithItsUnit) {
  for (std::string scale : {"", "scale 0.04 per frame2", "scale 25 per s2"}) {
    auto c = compile(fmt::format(R"(
scene "k" {{ start 1; end 11; fps 25 }}
cast b = ball {{ mass 25 }}
wind force 5 from 90deg {}
)",
                                 scale));
    ASSERT_TRUE(c->table) << messages(c->diags);
    double k = scale.empty() ? 0.01 : 0.04;  // 25 / 25² = 0.04
    // a = K·S/m downwind (−x), s = at²/2 after 10 frames.
    EXPECT_NEAR(c->row(11, 1).position[0], -0.5 * k * 31 / 25 * 100, 1e-12) << scale;
  }
  for (std::string bad : {"scale 0.02", "scale -1 per frame2", "scale 0.02 per hour"}) {
    auto c = compile("wind force 5 from 90deg " + bad + "\n");
    EXPECT_FALSE(c->table) << bad;
    EXPECT_NE(messages(c->diags).find(bad == "scale 0.02"            ? "needs a unit"
                                      : bad == "scale 0.02 per hour" ? "frame2"
                                                                     : "between 0 and"),
              std::string::npos)
        << messages(c->diags);
  }
}

// §4.2, SPEC §7: `color MATERIAL (r, g, b)` without frames is the starting colour, like
// `height 2`: the material is overridden from the first frame, and keys start from it.
TEST(Plan, ColourHasAnInitialForm) {
  auto c = compile(R"(
scene "k" { start 1; end 6 }
cast plain = ball { color red (0, 0, 1) }
cast keyed = ball {
  color red (0, 1, 0)
  color red (0, 0, 0) linear frames 3..5
}
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  auto colour = [&](int f, int object) {
    const auto& cs = c->row(f, object).colours;
    EXPECT_EQ(cs.size(), 1u) << f;
    return cs.empty() ? table::Vec3{-1, -1, -1} : cs[0].rgb;
  };
  for (int f = 1; f <= 6; ++f) {
    EXPECT_EQ(colour(f, 1), (table::Vec3{0, 0, 1})) << f;
    double g = f <= 3 ? 1 : f == 4 ? 0.5 : 0;
    EXPECT_NEAR(colour(f, 2)[1], g, 1e-12) << f;
    EXPECT_EQ(c->row(f, 2).colours[0].material, "red");
  }
  EXPECT_EQ(c->provenance.find(1, "colour red", 1)->source, Source::Declared);
  const Origin* o = c->provenance.find(2, "colour red", 4);
  ASSERT_TRUE(o);
  EXPECT_EQ(o->source, Source::Interpolated);
  EXPECT_EQ(o->start, Start::Declared);

  c = compile(R"(
scene "k" { start 1; end 6 }
cast b = ball { color rde (0, 0, 1) }
)");
  EXPECT_FALSE(c->table);
  EXPECT_NE(messages(c->diags).find("unknown material 'rde'; did you mean 'red'?"),
            std::string::npos)
      << messages(c->diags);
}

TEST(Plan, StaggerStartsAtItsAngleAndComesToRest) {
  auto c = compile(R"(
scene "k" { start 1; end 20 }
cast b = ball { stagger 4 swings 10deg about x frames 3..19 }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  EXPECT_EQ(c->row(2, 1).rotation, 0);
  EXPECT_NEAR(c->row(3, 1).rotation, 10, 1e-9);
  EXPECT_EQ(c->row(3, 1).rotationAxis, (table::Vec3{1, 0, 0}));
  EXPECT_NEAR(c->row(19, 1).rotation, 0, 1e-9);
  auto b = staggerBoundaries(16, 4);
  int sum = 0;
  for (size_t i = 1; i < b.size(); ++i) sum += b[i] - b[i - 1];
  EXPECT_EQ(sum, 16);  // the swings' frames sum to the range
}

TEST(Plan, SquashKeepsVolumeAlongTheMotion) {
  auto c = compile(R"(
scene "k" { start 1; end 5 }
cast b = ball { heading 90deg; squash 2 linear frames 1..5 }
track line = polyline (0, 0) (10, 0)
path b on line {
  constant 4 frames for 4 nowarn constant_from_rest
}
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  const auto& r = c->row(5, 1);
  EXPECT_NEAR(r.squash, 2, 1e-12);
  // Moving along +x with heading 90: the object's own +z.
  EXPECT_NEAR(r.squashAxis[2], 1, 1e-9);
}

TEST(Plan, TablesRoundTrip) {
  auto c = compile(R"(
scene "k" { start 1; end 6 }
cast b = ball { mass 5; stagger 2 swings 5deg frames 1..6; color red (0, 0, 1) frames 2..5 }
wind force 6 from 45deg
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  std::string text = table::write(*c->table);
  table::ReadError err;
  auto back = table::read(text, err);
  ASSERT_TRUE(back) << err.message;
  EXPECT_EQ(table::write(*back), text);
}

// A colour key without a start value starts from the colour the member shows: with
// `scheme red = white`, white's, not the model's red.
TEST(Plan, ColourKeyStartsFromTheSchemesMaterial) {
  auto c = compile(R"(
scene "k" { start 1; end 5 }
material white { color (1, 1, 1) }
cast plain = ball { color red (0, 0, 1) linear frames 1..5 }
cast schemed = ball { scheme red = white; color red (0, 0, 1) linear frames 1..5 }
)");
  ASSERT_TRUE(c->table) << messages(c->diags);
  auto rgbAt = [&](int frame, int object) {
    const auto& r = c->row(frame, object);
    EXPECT_EQ(r.colours.size(), 1u);
    return r.colours.at(0).rgb;
  };
  // Halfway: from red (1, 0, 0) and from white (1, 1, 1) toward blue (0, 0, 1).
  EXPECT_NEAR(rgbAt(3, 1)[0], 0.5, 1e-12);
  EXPECT_NEAR(rgbAt(3, 1)[1], 0.0, 1e-12);
  EXPECT_NEAR(rgbAt(3, 2)[0], 0.5, 1e-12);
  EXPECT_NEAR(rgbAt(3, 2)[1], 0.5, 1e-12);
  EXPECT_NEAR(rgbAt(1, 2)[1], 1.0, 1e-12);
  EXPECT_NEAR(rgbAt(5, 2)[2], 1.0, 1e-12);
}

TEST(Plan, GravityIsForHeightOnly) {
  auto c = compile(R"(
scene "k" { start 1; end 6 }
camera cam { tilt 10deg gravity frames 1..6 }
)");
  EXPECT_FALSE(c->table);
  EXPECT_NE(messages(c->diags).find("cannot use gravity: gravity and throw move a height"),
            std::string::npos);
}

}  // namespace
}  // namespace ctl

namespace ctl {
namespace {

// The verifier's findings are reported with the registry's codes and severities
// (plan.cpp looks each up by its code).
TEST(Plan, EveryVerifierFindingIsInTheDiagnosticRegistry) {
  for (int i = 0; i <= int(Finding::InvalidSegment); ++i) {
    Finding f = Finding(i);
    auto id = diagCodeNamed(findingCode(f));
    ASSERT_TRUE(id.has_value()) << findingCode(f);
    EXPECT_EQ(diagCodeInfo(*id).severity, isError(f) ? Severity::Error : Severity::Warning)
        << findingCode(f);
  }
}

}  // namespace
}  // namespace ctl
