// The ray tracer (SPEC §9): renders a Scene (scene.h) to a linear RGB image.
//
// Embree 3 finds which solid a ray meets first: every solid of every instance is cut at
// its top-level unions into parts (a primitive, or an intersection or difference), each
// one user-geometry primitive whose bounds are its own box carried through the instance
// transform; the callbacks only forward to the CSG (csg.h) and shape (shapes.h) code,
// which works in double precision on the instance's own transforms. A ray outside every
// part of a solid meets it at the earliest part entry, so a part is evaluated alone; a
// ray starting inside one evaluates the whole tree. Shadow rays ask the opaque solids
// with an occlusion query first; only the rays they let through walk the translucent ones.
// A pixel's camera rays go through Embree together, as packets of four (rtcIntersect4),
// the callbacks deciding each ray's crossing as they would for it alone.
//
// Shading, per hit: ambient + per light (diffuse + Phong specular) × shadow, where
// shadow rays go through the same CSG (holes let light through) and translucent solids
// pass a share of it (tinted by their colour, attenuated inside); mirror reflection;
// refraction into and out of translucent solids with exp(-rate · distance) attenuation
// inside; exponential fog toward the background; texture maps; up to maxDepth bounces.
//
// Anti-aliasing (sampling.h): n × n stratified, jittered samples per pixel — or, with
// `adaptive`, one ray per pixel and the n × n pattern only where neighbours differ.
// Either way the image is bit-identical whatever the thread count.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/image/image.h"
#include "runtime/trace/scene.h"
#include "runtime/trace/spans.h"

namespace ctl::runtime {

struct RenderSettings {
  int width = 320;
  int height = 240;
  int samplesPerAxis = 2;          // anti-aliasing: n × n samples; 1 = one ray per pixel centre
  std::uint64_t seed = 1989;       // chooses the jitter; same seed, same picture
  int maxDepth = 5;                // mirror and refraction bounces after the primary ray
  double minWeight = 1.0 / 512;    // secondary rays that would add less are not traced
  int tileSize = 16;               // pixels per side of a parallel work item
  bool adaptive = false;           // n × n samples only where a first, 1-ray pass has an edge
  double adaptiveThreshold = 0.3;  // colour distance (sampling.h) that makes an edge
  // A pixel's camera rays through Embree as packets (rtcIntersect4); false: one at a time.
  // The same picture either way, bit for bit; false is for tests and benchmarks.
  bool packets = true;
};

// Secondary rays (shadow, mirror, refraction) ignore surfaces closer than this to
// their origin, in set units, so a surface does not shadow or reflect itself.
inline constexpr double kSurfaceEpsilon = 1e-6;

// What one render() did: every ray cast through the scene — primary, shadow, mirror and
// refraction rays — counts once.
struct RenderStats {
  std::uint64_t rays = 0;
  std::uint64_t refinedPixels = 0;  // pixels traced with the full n × n pattern (n > 1)
  std::uint64_t reusedPixels = 0;   // pixels copied from a key frame (frame_reuse.h)
};

struct ReusableFrame;
struct Watch;
class TraceResources;

struct TracerState;  // Embree scenes, prepared solids, textures

// One frame's scene prepared for tracing. Construction validates the scene, loads its
// textures and builds Embree's acceleration structure; it throws std::runtime_error
// (naming the solid, the texture file or Embree's error) when that fails. The Tracer
// keeps its own copy of the scene. Tracing is thread-safe.
//
// `watch`: the boxes (frame_reuse.h) whose meeting lowers how long a sample stays valid.
// `resources`: the job's Embree device and textures (trace_resources.h), which must
// outlive the tracer; without them the tracer makes its own.
class Tracer {
 public:
  explicit Tracer(const Scene& scene);
  Tracer(const Scene& scene, Watch watch);
  Tracer(const Scene& scene, Watch watch, TraceResources* resources);
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  // With `kept`, this is frame position `frame` of a job: the pixels still valid are
  // copied from `kept`, and those traced are kept there (sampling.h, frame_reuse.h).
  Image render(const RenderSettings& settings, RenderStats* stats = nullptr,
               ReusableFrame* kept = nullptr, int frame = 0) const;

  // The colour seen along one world ray (direction need not be unit).
  Rgb trace(const Ray& ray, const RenderSettings& settings) const;

 private:
  std::unique_ptr<TracerState> state_;
};

// Tracer(scene).render(settings).
Image render(const Scene& scene, const RenderSettings& settings);

}  // namespace ctl::runtime
