// Wire-frame frames per second at 640 x 480 on one core (SPEC §9, §11: "the wire frame
// plays faster than real time"; the floor is 25 fps, the aim ten times that).
//
// Flagship: examples/hit-the-show/room.ctl compiled to its animation table, every frame's
// scene built from the table as `ctl render --renderer wire` builds it (before timing);
// each iteration draws the next of its 240 frames. Crowd: 100 robots on a floor plane, to
// show how the cost grows with the line work. Both clear the image and draw every line;
// the figure `fps` is frames per CPU second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>

#include "runtime/trace/csg.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/wire/wire.h"
#include "tests/support/compiled_script.h"

namespace {

using namespace ctl::runtime;

Primitive prim(Shape kind, Vec3 centre, Vec3 scale) {
  Primitive p;
  p.shape = kind;
  p.centre = tableVec(centre);
  p.scale = tableVec(scale);
  return p;
}

// A robot head: a red helmet (head2 * (head - head5)) and a black eye.
// inspection.ctl's robot: a red helmet (head2 * (head - head5)) and a black eye.
Model robot() {
  Model m;
  m.name = "robot";
  m.primitives = {prim(Shape::Sphere, {0, 1, 0}, Vec3(0.7)),
                  prim(Shape::Sphere, {0, 1, 0}, Vec3(0.675)),
                  prim(Shape::Cube, {0, 1.8, 0}, Vec3(1.6)),
                  prim(Shape::Sphere, {0.25, 1.25, -0.5}, Vec3(0.075))};
  Solid helmet;
  csgCombine(
      helmet.tree, CsgOp::Intersection, csgLeaf(helmet.tree, 2),
      csgCombine(helmet.tree, CsgOp::Difference, csgLeaf(helmet.tree, 0), csgLeaf(helmet.tree, 1)));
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

// Every frame of the flagship's first scene, as the wire renderer gets them; none (and
// the diagnostics printed) when it does not compile.
std::vector<Scene> flagship() {
  const std::string script = std::string(CTL_SOURCE_DIR) + "/examples/hit-the-show/room.ctl";
  const ctl::test_support::CompiledScript compiled = ctl::test_support::compileScriptFile(script);
  const std::optional<ctl::table::Table>& table = compiled.table;
  std::vector<Scene> out;
  if (!table) {
    std::cerr << compiled.diagnostics;
    return out;
  }
  const TableScenes prepared = prepareScenes(*table);
  for (int f = table->firstFrame; f <= table->lastFrame; ++f) out.push_back(sceneAt(prepared, f));
  return out;
}

Scene crowd() {
  Scene s;
  s.models = {robot()};
  Model floor;
  floor.primitives = {prim(Shape::Plane, {0, 0, 0}, Vec3(1.0))};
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

void BM_WireFlagship(benchmark::State& state, const std::vector<Scene>& frames) {
  WireSettings ws;
  ws.width = 640;
  ws.height = 480;
  size_t f = 0, segments = 0;
  for (auto _ : state) {
    const Scene& s = frames[f++ % frames.size()];
    Image im = renderWire(s, ws);
    benchmark::DoNotOptimize(im.rgb.data());
  }
  for (const Scene& s : frames) segments = std::max(segments, wireSegmentCount(s, true));
  state.counters["fps"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["frames"] = double(frames.size());
  state.counters["max_segments"] = double(segments);
}

// Drawing only, into one image cleared once: what a player that reuses its buffer pays.
void BM_WireFlagshipDrawOnly(benchmark::State& state, const std::vector<Scene>& frames) {
  Image im = makeImage(640, 480);
  const WireSettings ws;
  size_t f = 0;
  for (auto _ : state) {
    const Scene& s = frames[f++ % frames.size()];
    drawWire(im, s, perspectiveView(s.camera, 640, 480), ws);
    benchmark::DoNotOptimize(im.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WireCrowd(benchmark::State& state) {
  const Scene s = crowd();
  WireSettings ws;
  ws.width = 640;
  ws.height = 480;
  for (auto _ : state) {
    Image im = renderWire(s, ws);
    benchmark::DoNotOptimize(im.rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(1, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["segments"] = double(wireSegmentCount(s, true));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<Scene> frames = flagship();
  if (frames.empty()) return 1;
  benchmark::RegisterBenchmark("BM_WireFlagship", BM_WireFlagship, frames)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_WireFlagshipDrawOnly", BM_WireFlagshipDrawOnly, frames)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_WireCrowd", BM_WireCrowd)->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
