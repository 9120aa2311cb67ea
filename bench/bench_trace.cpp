// bench_trace: the tracer's rays per second per core on one frame, against a bare-Embree
// driver on the same geometry — a benchmark, not a test (issue 11).
//   build/bench/bench_trace [--width W] [--samples S] [--repeat N] [SCRIPT FRAME]...
// Default: the flagship frames, examples/hit-the-show/room.ctl frame 45 and alien.ctl
// frame 81, 256 px wide, 1 sample. Both sides run on one thread and are timed in CPU
// seconds, interleaved N times in the same run (the best of each kept), so the ratio
// holds on a loaded machine.
//
// ctl: `Tracer::render`, every ray counted (primary, shadow, mirror, refraction), shading
// included. Bare Embree: every primitive of every solid tessellated (runtime/export/mesh.h,
// 32 segments, 16 rings; CSG not applied, so it is at least the work of the real surfaces)
// as one triangle mesh, one closest-hit rtcIntersect1 per pixel sample through the same
// camera, nothing shaded. The ratio ctl ÷ bare is what issue 11 asks to be at least 0.4.
// `image` is a hash of the rendered pixels: an optimisation that keeps it keeps the
// picture byte-identical. Last, bare Embree's direct light on the same mesh: the camera
// rays and one occlusion ray from each hit to each light it faces, nothing shaded, a ray
// at a time and in coherent streams (what bench/pov_compare/run calls the floor).
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <xxhash.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include "base/integer.h"
#include "runtime/export/mesh.h"
#include "runtime/output/render_job.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/shapes.h"
#include "runtime/trace/tracer.h"
#include "tests/support/compiled_script.h"

namespace {

using namespace ctl;

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// An Embree closest-hit query along r, in float, unbounded.
RTCRayHit closestHitQuery(const runtime::Ray& r) {
  RTCRayHit rh{};
  rh.ray.org_x = float(r.origin.x);
  rh.ray.org_y = float(r.origin.y);
  rh.ray.org_z = float(r.origin.z);
  rh.ray.dir_x = float(r.direction.x);
  rh.ray.dir_y = float(r.direction.y);
  rh.ray.dir_z = float(r.direction.z);
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

struct BareEmbree {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::size_t triangles = 0;
  explicit BareEmbree(const runtime::Scene& sc) {
    device = rtcNewDevice(nullptr);
    scene = rtcNewScene(device);
    std::vector<float> points;
    std::vector<unsigned> indices;
    for (const runtime::Instance& inst : sc.instances) {
      const runtime::Model& model = sc.models[std::size_t(inst.model)];
      for (const runtime::Primitive& p : model.primitives) {
        const runtime::Mesh m = runtime::transformed(runtime::primitiveMesh(p), inst.transform);
        const auto base = unsigned(points.size() / 3);
        for (const runtime::Vec3& v : m.points)
          points.insert(points.end(), {float(v.x), float(v.y), float(v.z)});
        for (const auto& t : m.triangles)
          indices.insert(indices.end(), {base + t[0], base + t[1], base + t[2]});
      }
    }
    triangles = indices.size() / 3;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), points.size() / 3));
    std::copy(points.begin(), points.end(), vb);
    auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), triangles));
    std::copy(indices.begin(), indices.end(), ib);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcCommitScene(scene);
  }
  ~BareEmbree() {
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
  }
  BareEmbree(const BareEmbree&) = delete;
  BareEmbree& operator=(const BareEmbree&) = delete;

  // Primary rays through the same sample positions as the tracer's n × n grid (cell
  // centres); returns how many hit, so that the work cannot be optimised away.
  std::uint64_t trace(const runtime::CameraFrame& frame, int n) const {
    std::uint64_t hits = 0;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width; ++x)
        for (int j = 0; j < n; ++j)
          for (int i = 0; i < n; ++i) {
            const runtime::Ray r = runtime::primaryRay(frame, x + (i + 0.5) / n, y + (j + 0.5) / n);
            RTCRayHit rh = closestHitQuery(r);
            rtcIntersect1(scene, &ctx, &rh);
            hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
          }
    return hits;
  }

  // The least Embree spends on the frame's direct light, nothing shaded: the camera rays
  // above, and from each hit one occlusion ray to each light its surface faces (the
  // geometric normal turned toward the camera, as the tracer turns it), the ray started
  // a little off the surface. Mirror and refraction rays are left out, and so is CSG, so
  // this is below what any tracer that asks Embree the same questions can spend.
  // `streams`: in tiles of 8 × 8 pixels, each tile's camera rays as one coherent stream
  // (rtcIntersect1M), then each light's shadow rays as another (rtcOccluded1M); else a
  // ray at a time. Returns the shadow rays cast (none are optimised away: they are
  // counted, and how many were stopped is added in).
  struct DirectLight {
    std::uint64_t cameraHits = 0, shadowRays = 0, stopped = 0;
  };
  DirectLight directLight(const runtime::CameraFrame& frame, int n,
                          const std::vector<runtime::Light>& lights, bool streams) const {
    DirectLight out;
    constexpr int kTile = 8;
    std::vector<RTCRayHit> camera;
    std::vector<RTCRay> shadow;
    std::vector<runtime::Ray> sourceRays;
    RTCIntersectContext ctx;
    for (int ty = 0; ty < frame.height; ty += kTile)
      for (int tx = 0; tx < frame.width; tx += kTile) {
        camera.clear();
        sourceRays.clear();
        for (int y = ty; y < std::min(ty + kTile, frame.height); ++y)
          for (int x = tx; x < std::min(tx + kTile, frame.width); ++x)
            for (int j = 0; j < n; ++j)
              for (int i = 0; i < n; ++i) {
                const runtime::Ray r =
                    runtime::primaryRay(frame, x + (i + 0.5) / n, y + (j + 0.5) / n);
                camera.push_back(closestHitQuery(r));
                sourceRays.push_back(r);
              }
        rtcInitIntersectContext(&ctx);
        if (streams) {
          ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
          rtcIntersect1M(scene, &ctx, camera.data(), unsigned(camera.size()), sizeof(RTCRayHit));
        } else {
          for (RTCRayHit& rh : camera) rtcIntersect1(scene, &ctx, &rh);
        }
        for (const RTCRayHit& rh : camera)
          out.cameraHits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        for (const runtime::Light& light : lights) {
          shadow.clear();
          for (std::size_t k = 0; k < camera.size(); ++k) {
            const RTCRayHit& rh = camera[k];
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
            const runtime::Ray& r = sourceRays[k];
            runtime::Vec3 normal =
                glm::normalize(runtime::Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
            if (glm::dot(normal, r.direction) > 0.0) normal = -normal;
            const runtime::Vec3 p = r.origin + double(rh.ray.tfar) * r.direction + 1e-4 * normal;
            runtime::Vec3 toLight;
            double distance = std::numeric_limits<double>::infinity();
            if (light.type == runtime::LightType::Infinite) {
              toLight = -glm::normalize(light.direction);
            } else {
              toLight = light.origin - p;
              distance = glm::length(toLight);
              toLight /= distance;
            }
            if (glm::dot(normal, toLight) <= 0.0) continue;
            RTCRay s{};
            s.org_x = float(p.x);
            s.org_y = float(p.y);
            s.org_z = float(p.z);
            s.dir_x = float(toLight.x);
            s.dir_y = float(toLight.y);
            s.dir_z = float(toLight.z);
            s.tfar = float(distance);
            s.mask = 0xffffffffu;
            shadow.push_back(s);
          }
          rtcInitIntersectContext(&ctx);
          if (streams) {
            rtcOccluded1M(scene, &ctx, shadow.data(), unsigned(shadow.size()), sizeof(RTCRay));
          } else {
            for (RTCRay& s : shadow) rtcOccluded1(scene, &ctx, &s);
          }
          out.shadowRays += shadow.size();
          for (const RTCRay& s : shadow) out.stopped += s.tfar < 0.0f;
        }
      }
    return out;
  }
};

}  // namespace

int main(int argc, char** argv) {
  int width = 256, samples = 1, repeat = 3;
  // The frame read as text (an int in CLI11's pair conversion trips -Wmaybe-uninitialized).
  std::vector<std::pair<std::string, std::string>> given;
  CLI::App app{"The tracer's rays per CPU second against bare Embree (a benchmark, not a test)"};
  app.add_option("SCRIPT FRAME", given,
                 "Scripts and their frames (default: the flagship's room 45 and alien 81)");
  app.add_option("--width", width, "Image width in pixels")->check(CLI::Range(1, 1 << 30));
  app.add_option("--samples", samples, "Samples per pixel")->check(CLI::Range(0, 1 << 30));
  app.add_option("--repeat", repeat, "Interleaved runs of each side (the best kept)")
      ->check(CLI::Range(1, 1 << 30));
  CLI11_PARSE(app, argc, argv);
  std::vector<std::pair<std::string, int>> frames;
  for (const auto& [script, word] : given) {
    int f = 0;
    if (!base::parseUnsignedInt(word, f))
      return app.exit(CLI::ValidationError("SCRIPT FRAME", "'" + word + "' is not a frame number"));
    frames.emplace_back(script, f);
  }
  if (frames.empty()) {
    frames = {{std::string(CTL_SOURCE_DIR) + "/examples/hit-the-show/room.ctl", 45},
              {std::string(CTL_SOURCE_DIR) + "/examples/hit-the-show/alien.ctl", 81}};
  }
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);

  for (const auto& [script, frameNumber] : frames) {
    const test_support::CompiledScript compiled = test_support::compileScriptFile(script);
    if (!compiled.table) {
      std::cerr << compiled.diagnostics;
      return 1;
    }
    const table::Table& t = *compiled.table;
    const runtime::RenderSettings rs = runtime::renderSettingsFor(t, width, samples);
    const runtime::TableScenes scenes = runtime::prepareScenes(t);
    const runtime::Scene scene = runtime::sceneAt(scenes, frameNumber);
    const runtime::Tracer tracer(scene);
    const BareEmbree bare(scene);
    const runtime::CameraFrame camera = runtime::cameraFrame(scene.camera, rs.width, rs.height);
    const int n = std::max(rs.samplesPerAxis, 1);

    double ctlBest = 1e300, bareBest = 1e300, singleBest = 1e300, streamBest = 1e300;
    std::uint64_t rays = 0, hash = 0, bareHits = 0;
    BareEmbree::DirectLight direct;
    for (int k = 0; k < repeat; ++k) {
      double t0 = cpuSeconds();
      runtime::RenderStats stats;
      const runtime::Image image = tracer.render(rs, &stats);
      ctlBest = std::min(ctlBest, cpuSeconds() - t0);
      rays = stats.rays;
      hash = XXH3_64bits(image.rgb.data(), image.rgb.size() * sizeof(float));
      t0 = cpuSeconds();
      bareHits = bare.trace(camera, n);
      bareBest = std::min(bareBest, cpuSeconds() - t0);
      t0 = cpuSeconds();
      direct = bare.directLight(camera, n, scene.lights, false);
      singleBest = std::min(singleBest, cpuSeconds() - t0);
      t0 = cpuSeconds();
      direct = bare.directLight(camera, n, scene.lights, true);
      streamBest = std::min(streamBest, cpuSeconds() - t0);
    }
    const double bareRays = double(rs.width) * rs.height * n * n;
    const double ctlRate = double(rays) / ctlBest, bareRate = bareRays / bareBest;
    std::cout << fmt::format("{} frame {} at {}x{}, {} sample(s): image {:016x}\n",
                             std::filesystem::path(script).filename().string(), frameNumber,
                             rs.width, rs.height, n * n, hash);
    std::cout << fmt::format(
        "  ctl        {:.4f} CPU s, {:.0f} rays ({:.2f} a sample), {:.3f} Mrays/s a core\n",
        ctlBest, double(rays), double(rays) / bareRays, ctlRate / 1e6);
    std::cout << fmt::format(
        "  bare Embree {:.4f} CPU s, {:.0f} primary rays ({:.0f} hit) on {} triangles, {:.3f} "
        "Mrays/s a core\n",
        bareBest, bareRays, double(bareHits), bare.triangles, bareRate / 1e6);
    std::cout << fmt::format("  ratio ctl / bare Embree: {:.3f} (target >= 0.40)\n",
                             ctlRate / bareRate);
    std::cout << fmt::format(
        "  bare Embree, direct light: {:.0f} camera rays ({} hit) and {} shadow rays ({} "
        "stopped), nothing shaded: {:.4f} CPU s a ray at a time, {:.4f} CPU s in streams\n",
        bareRays, direct.cameraHits, direct.shadowRays, direct.stopped, singleBest, streamBest);
    std::cout << fmt::format("  ctl ÷ bare Embree's direct light, CPU: {:.2f} (streams {:.2f})\n",
                             ctlBest / singleBest, ctlBest / streamBest);
  }
  return 0;
}
