// Wire-frame frames per second at 640 x 480 on one core (SPEC §9, §11: "the wire frame
// plays faster than real time"; the floor is 25 fps, the aim ten times that).
//
// Inspection: the flagship example (examples/inspection.ctl) built by hand until scenes
// come from the animation table: the studio set's robot at (5, 0, 5) and the two cast
// robots (chief, blue) riding toward the camera, the camera at (0, 3, -12) panning; each
// iteration draws a different frame of 120. Crowd: 100 robots on a floor plane, 40 x
// the line work, to show how the cost grows. Both clear the image and draw every line;
// the figure `fps` is frames per CPU second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/csg.h"
#include "runtime/wire.h"

namespace {

using namespace ctl::runtime;

Primitive prim(PrimitiveKind kind, Vec3 centre, Vec3 scale) {
  Primitive p;
  p.kind = kind;
  p.centre = centre;
  p.scale = scale;
  return p;
}

// inspection.ctl's robot: a red helmet (head2 * (head - head5)) and a black eye.
Model robot() {
  Model m;
  m.name = "robot";
  m.primitives = {prim(PrimitiveKind::sphere, {0, 1, 0}, Vec3(0.7)),
                  prim(PrimitiveKind::sphere, {0, 1, 0}, Vec3(0.675)),
                  prim(PrimitiveKind::cube, {0, 1.8, 0}, Vec3(1.6)),
                  prim(PrimitiveKind::sphere, {0.25, 1.25, -0.5}, Vec3(0.075))};
  Solid helmet;
  csgCombine(
      helmet.tree, CsgOp::intersect, csgLeaf(helmet.tree, 2),
      csgCombine(helmet.tree, CsgOp::subtract, csgLeaf(helmet.tree, 0), csgLeaf(helmet.tree, 1)));
  helmet.material.name = "red_metal";
  helmet.material.colour = {1, 0, 0};
  Solid eye;
  csgLeaf(eye.tree, 3);
  eye.material.name = "black";
  eye.material.colour = {0, 0, 0};
  m.solids = {helmet, eye};
  return m;
}

Mat4 at(Vec3 p, double heading) {
  return glm::rotate(glm::translate(Mat4(1.0), p), glm::radians(heading), Vec3(0, 1, 0));
}

// Frame f of 120 of the inspection scene.
void inspectionFrame(Scene& s, int f) {
  const double t = f / 120.0;
  s.instances[1].transform = at({2 + 4 * std::sin(3 * t), 0, -4 + 10 * t}, 40 * t);
  s.instances[2].transform = at({2 + 4 * std::sin(3 * t - 0.3), 0, -5 + 10 * t}, 40 * t - 5);
  s.camera.heading = 10 + 20 * t;
  s.camera.lensAngle = 45 - 15 * t;
}

Scene inspection() {
  Scene s;
  s.models = {robot()};
  s.instances = {{0, at({5, 0, 5}, 0), {}}, {0, Mat4(1.0), {}}, {0, Mat4(1.0), {}}};
  s.instances[2].overrides.push_back({"red_metal", Material{}});
  s.instances[2].overrides[0].replacement.colour = {0.1, 0.2, 0.8};
  s.camera.position = {0, 3, -12};
  s.camera.tilt = -8;
  inspectionFrame(s, 0);
  return s;
}

Scene crowd() {
  Scene s;
  s.models = {robot()};
  Model floor;
  floor.primitives = {prim(PrimitiveKind::plane, {0, 0, 0}, Vec3(1.0))};
  Solid f;
  csgLeaf(f.tree, 0);
  f.material.colour = {0.5, 0.5, 0.5};
  floor.solids = {f};
  s.models.push_back(floor);
  s.instances.push_back({1, Mat4(1.0), {}});
  for (int i = 0; i < 100; ++i)
    s.instances.push_back({0, at({-9 + 2.0 * (i % 10), 0, 2.0 * (i / 10)}, 7.0 * i), {}});
  s.camera.position = {0, 6, -14};
  s.camera.tilt = -18;
  s.camera.lensAngle = 60;
  return s;
}

void run(benchmark::State& state, Scene s, bool animate) {
  WireSettings ws;
  ws.width = 640;
  ws.height = 480;
  int f = 0;
  for (auto _ : state) {
    if (animate) inspectionFrame(s, f++ % 120);
    Image im = renderWire(s, ws);
    benchmark::DoNotOptimize(im.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["segments"] = double(wireSegmentCount(s, true));
}

void BM_WireInspection(benchmark::State& state) {
  run(state, inspection(), true);
}
void BM_WireCrowd(benchmark::State& state) {
  run(state, crowd(), false);
}

// Drawing only, into one image cleared once: what a player that reuses its buffer pays.
void BM_WireInspectionDrawOnly(benchmark::State& state) {
  Scene s = inspection();
  Image im = makeImage(640, 480);
  const WireSettings ws;
  int f = 0;
  for (auto _ : state) {
    inspectionFrame(s, f++ % 120);
    drawWire(im, s, perspectiveView(s.camera, 640, 480), ws);
    benchmark::DoNotOptimize(im.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_WireInspection)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WireInspectionDrawOnly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WireCrowd)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
