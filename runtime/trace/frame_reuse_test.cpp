// Frame-to-frame reuse: what counts as a change, which pixels may be copied, and the
// promise itself — frames that copy pixels from a key frame are exactly, bit for bit,
// the frames rendered alone, with and without adaptive sampling, on 1 and 2 threads.
#include "runtime/trace/frame_reuse.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/tracer.h"
#include "tests/support/compiled_script.h"

namespace ctl::runtime {
namespace {

// ---------------------------------------------------------------- what changes

Scene twoBalls() {
  Scene s;
  Model ball;
  ball.name = "ball";
  Primitive p;
  p.shape = Shape::Sphere;
  p.scale = {0.5, 0.5, 0.5};
  ball.primitives.push_back(p);
  Solid solid;
  csgLeaf(solid.tree, 0);
  ball.solids.push_back(solid);
  s.models.push_back(ball);
  s.instances.push_back(Instance{0, glm::translate(Mat4(1.0), Vec3(-2, 0, 0)), {}});
  s.instances.push_back(Instance{0, glm::translate(Mat4(1.0), Vec3(2, 0, 0)), {}});
  s.lights.push_back(Light{});
  return s;
}

bool holds(const Aabb& box, const Vec3& lo, const Vec3& hi) {
  return box.lo.x <= lo.x && box.lo.y <= lo.y && box.lo.z <= lo.z && box.hi.x >= hi.x &&
         box.hi.y >= hi.y && box.hi.z >= hi.z;
}

TEST(FrameReuse, TheSameSceneChangesNothing) {
  const SceneChange c = sceneChange(twoBalls(), twoBalls());
  EXPECT_FALSE(c.everything);
  EXPECT_TRUE(c.instances.empty());
}

TEST(FrameReuse, AMovedInstanceIsAChange) {
  Scene moved = twoBalls();
  moved.instances[1].transform = glm::translate(Mat4(1.0), Vec3(2, 1, 0));
  const SceneChange c = sceneChange(twoBalls(), moved);
  EXPECT_FALSE(c.everything);
  EXPECT_EQ(c.instances, std::vector<int>{1});
}

TEST(FrameReuse, ARecolouredInstanceIsAChange) {
  Scene recoloured = twoBalls();
  MaterialOverride o;
  o.replacement.colour = {1, 0, 0};
  recoloured.instances[0].overrides.push_back(o);
  const SceneChange c = sceneChange(twoBalls(), recoloured);
  EXPECT_FALSE(c.everything);
  EXPECT_EQ(c.instances, std::vector<int>{0});
}

TEST(FrameReuse, AnInstanceIsBoxedTightlyAroundItsPrimitives) {
  const Scene s = twoBalls();
  const Aabb b = instanceBounds(s, s.instances[1]);
  EXPECT_TRUE(holds(b, Vec3(1.5, -0.5, -0.5), Vec3(2.5, 0.5, 0.5)));
  EXPECT_GT(b.lo.x, 1.49);  // padded, but not by much
  EXPECT_LT(b.hi.y, 0.51);
}

TEST(FrameReuse, TheWatchBoxesEachChangeWhereItWasAndWhereItGoes) {
  // Ball 1 rises a unit a frame from position 5 on; position 8 turns the camera.
  const Scene now = twoBalls();
  std::vector<Scene> later(4, now);
  for (int k = 0; k < 4; ++k)
    later[k].instances[1].transform = glm::translate(Mat4(1.0), Vec3(2, k + 1, 0));
  later[3].camera.heading = 10;
  std::vector<const Scene*> pointers;
  for (const Scene& l : later) pointers.push_back(&l);
  const Watch w = watchFor(now, 4, pointers);
  EXPECT_EQ(w.horizon, 7);  // position 8 changes everything
  ASSERT_EQ(w.boxes.size(), 4u);
  EXPECT_EQ(w.boxes[0].frame, 5);  // where it was, from the first frame it moves in
  EXPECT_TRUE(holds(w.boxes[0].box, Vec3(1.5, -0.5, -0.5), Vec3(2.5, 0.5, 0.5)));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(w.boxes[k + 1].frame, 5 + k);
    EXPECT_TRUE(holds(w.boxes[k + 1].box, Vec3(1.5, k + 0.5, -0.5), Vec3(2.5, k + 1.5, 0.5)));
  }
  EXPECT_EQ(watchFor(now, 4, {}).horizon, 4);
}

TEST(FrameReuse, TheCameraALightTheWorldOrTheCastChangeEverything) {
  const auto everything = [](auto edit) {
    Scene s = twoBalls();
    edit(s);
    return sceneChange(twoBalls(), s).everything;
  };
  EXPECT_TRUE(everything([](Scene& s) { s.camera.heading = 1; }));
  EXPECT_TRUE(everything([](Scene& s) { s.lights[0].intensity = 0.5; }));
  EXPECT_TRUE(everything([](Scene& s) { s.lights.push_back(Light{}); }));
  EXPECT_TRUE(everything([](Scene& s) { s.background = Rgb(1); }));
  EXPECT_TRUE(everything([](Scene& s) { s.ambient = Rgb(0.3); }));
  EXPECT_TRUE(everything([](Scene& s) { s.fog.density = 0.1; }));
  EXPECT_TRUE(everything([](Scene& s) { s.models[0].primitives[0].scale[0] = 2; }));
  EXPECT_TRUE(everything([](Scene& s) { s.instances.pop_back(); }));
}

TEST(FrameReuse, ADegenerateInstanceIsBoxedAsAllOfSpace) {
  Scene s = twoBalls();
  s.instances[0].transform = Mat4(std::numeric_limits<double>::quiet_NaN());
  const Aabb b = instanceBounds(s, s.instances[0]);
  EXPECT_TRUE(std::isinf(b.lo.x) && b.lo.x < 0 && std::isinf(b.hi.y) && b.hi.y > 0);
}

TEST(FrameReuse, AdaptiveSamplingReusesOnlyPixelsWhoseNeighboursAreClean) {
  ReusableFrame kept;
  kept.image = makeImage(5, 3);
  kept.validThrough.assign(15, 9);
  kept.validThrough[1 * 5 + 2] = 6;  // the middle pixel runs out after position 6
  const auto before = reusablePixels(kept, 6, true);
  EXPECT_EQ(std::count(before.begin(), before.end(), 1), 15);
  const auto full = reusablePixels(kept, 7, false);
  const auto adaptive = reusablePixels(kept, 7, true);
  EXPECT_EQ(std::count(full.begin(), full.end(), 0), 1);
  EXPECT_EQ(std::count(adaptive.begin(), adaptive.end(), 0), 5);
  for (const int p : {2, 6, 7, 8, 12}) EXPECT_EQ(adaptive[p], 0) << p;
  const auto after = reusablePixels(kept, 10, false);
  EXPECT_EQ(std::count(after.begin(), after.end(), 1), 0);
  kept.validThrough.pop_back();  // validity that does not fit: nothing is reused
  const auto none = reusablePixels(kept, 7, false);
  EXPECT_EQ(std::count(none.begin(), none.end(), 1), 0);
}

// ---------------------------------------------------------------- the promise

// A room corner under two lights with a mirror ball, a glass ball, a torus and a CSG
// head; a red ball rolls in front of them (the shape of bench/pov_compare's scene).
constexpr const char* kRolling = R"(
scene "rolling" { start 1; end 10; width 96; set corner }
material grey { color (0.6, 0.6, 0.55); reflection 0.2 }
material cream { color (0.85, 0.8, 0.7) }
material red { color (0.8, 0.15, 0.1); reflection 0.6 }
material chrome { color (0.9, 0.9, 0.9); mirror 0.8; reflection 1 }
material glass { color (0.95, 0.95, 1); surface 0.1; translucency 0.9; refraction 1.5 }
material gold { color (0.9, 0.7, 0.2); reflection 0.8 }
model room {
  primitive floor = plane
  primitive back = cube { center (0, 2.5, 4.1); scale (12, 5, 0.2) }
  display floor made_of grey
  display back made_of cream
}
model things {
  primitive head = sphere { center (0, 1, 1); scale 0.7 }
  primitive inner = sphere { center (0, 1, 1); scale 0.675 }
  primitive cut = cube { center (0, 1.8, 1); scale 1.6 }
  primitive lens = sphere { center (-1.6, 0.6, 0); scale 0.6 }
  primitive ball = sphere { center (1.8, 0.5, 1.5); scale 0.5 }
  primitive ring = torus { center (1.6, 0.2, -0.6); scale 0.6; tube 0.3 }
  display cut * (head - inner) made_of red
  display lens made_of glass
  display ball made_of chrome
  display ring made_of gold
}
model red_ball {
  primitive b = sphere { center (0, 0.35, 0); scale 0.35 }
  display b made_of red
}
set corner {
  model room
  model things
  light key = point { at (-3, 6, -5) }
  light fill = point { at (4, 4, -3); intensity 0.5 }
  background (0.2, 0.25, 0.35)
}
track across = bspline (-3, -1.5) (-1, -2) (1, -1.8) (3, -1.2)
cast roller = red_ball { heading tangent frames 1..10 }
path roller on across { ease 9 frames to end }
camera front { at (0.5, 2.2, -6); heading point (0, 1) frames 1..10; tilt -12deg; lens 45deg }
shots { front 1..10 }
)";

RenderSettings settings(const table::Table& t, bool adaptive) {
  RenderSettings rs;
  rs.width = 96;
  rs.height = imageHeight(t, 96);
  rs.samplesPerAxis = 2;
  rs.adaptive = adaptive;
  return rs;
}

// Frames 1-10 rendered as a job carrying pixels from frame to frame (horizon: `ahead`
// frames), each compared with the frame rendered alone: the same floats. Returns the
// share of pixels the frames reused.
double reuseMatches(const table::Table& t, bool adaptive, int threads, int ahead) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const TableScenes scenes = prepareScenes(t);
  const RenderSettings rs = settings(t, adaptive);
  std::vector<Scene> frames;
  for (int f = 1; f <= 10; ++f) frames.push_back(sceneAt(scenes, f));
  ReusableFrame kept;
  std::uint64_t reused = 0, pixels = 0;
  for (int at = 0; at < 10; ++at) {
    std::vector<const Scene*> later;
    for (int k = at + 1; k < std::min(10, at + 1 + ahead); ++k) later.push_back(&frames[k]);
    RenderStats stats;
    const Image copied =
        Tracer(frames[at], watchFor(frames[at], at, later)).render(rs, &stats, &kept, at);
    EXPECT_EQ(copied.rgb, Tracer(frames[at]).render(rs).rgb) << "frame " << at + 1;
    reused += stats.reusedPixels;
    pixels += static_cast<std::uint64_t>(rs.width) * rs.height;
  }
  return double(reused) / double(pixels);
}

TEST(FrameReuse, FramesThatCopyPixelsAreTheFramesRenderedAlone) {
  const table::Table t = test_support::compiledTable("rolling.ctl", kRolling);
  for (const bool adaptive : {false, true})
    for (const int threads : {1, 2}) {
      SCOPED_TRACE(testing::Message()
                   << (adaptive ? "adaptive" : "full") << ", " << threads << " threads");
      // Not a vacuous pass: most pixels are copied, and not all. A horizon of 3 frames
      // traces every pixel again every 4th frame.
      for (const int ahead : {3, 64}) {
        const double share = reuseMatches(t, adaptive, threads, ahead);
        EXPECT_GT(share, 0.5) << ahead;
        EXPECT_LT(share, 0.9) << ahead;
      }
    }
}

TEST(FrameReuse, PixelsThatWatchedNothingWouldBeWrong) {
  // The check above can fail: pixels traced in frame 1 and told that nothing changes
  // until frame 10 are copied where the rolling ball has moved, and frame 10 differs
  // from frame 10 rendered alone.
  const table::Table t = test_support::compiledTable("rolling.ctl", kRolling);
  const TableScenes scenes = prepareScenes(t);
  const RenderSettings rs = settings(t, false);
  ReusableFrame kept;
  Watch blind;
  blind.horizon = 9;
  Tracer(sceneAt(scenes, 1), blind).render(rs, nullptr, &kept, 0);
  const Scene last = sceneAt(scenes, 10);
  EXPECT_NE(Tracer(last).render(rs, nullptr, &kept, 9).rgb, Tracer(last).render(rs).rgb);
}

}  // namespace
}  // namespace ctl::runtime
