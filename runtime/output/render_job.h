// Rendering a table's frames to image files (`ctl render`, docs/render.md): which frames
// (--frames, --shard), where (the #### pattern), whether a frame needs rendering again
// (its content hash, kept in a manifest beside the frames), and the loop that does it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/image/frame_pattern.h"  // framePath: where each frame is written
#include "runtime/output/manifest.h"      // the manifest beside the frames
#include "runtime/trace/tracer.h"
#include "table/table.h"

namespace ctl::runtime {

// Which frames: a frame list (table/frame_list.h, "1-420x2,500") and then, optionally:
// "i/n": the i-th of n shards, 1 <= i <= n.
struct Shard {
  int index = 1;
  int count = 1;
};
std::optional<Shard> parseShard(std::string_view spec, std::string& error);

// The shard's share of `frames`: every n-th frame starting at the i-th, so that shards of
// one range are about equally heavy and together hold each frame exactly once.
std::vector<int> shardOf(const std::vector<int>& frames, Shard shard);

// Samples per pixel to the tracer's n × n grid: n = round(√samples), at least 1.
int samplesPerAxis(int samples);

// The tracer settings for a table: its width (or `width` when > 0), the height from the
// field ratio, its render samples and depth (or `samples` when > 0).
RenderSettings renderSettingsFor(const table::Table& table, int width = 0, int samples = 0);

// The content hash of one frame: its rows, the camera that films it, the objects, the
// models section, the field, the tracer settings, the renderer and its version —
// everything its picture depends on — as 32 hex digits (XXH3, 128 bits).
// The renderer that draws the frames: the ray tracer (tracer.h) or the wire frame (wire.h).
enum class Renderer { ray, wire };

// "ray" or "wire" (the render block's `renderer`, `ctl render --renderer`); nullopt else.
std::optional<Renderer> rendererNamed(std::string_view name);
const char* rendererName(Renderer renderer);

std::string frameHash(const table::Table& table, int frame, const RenderSettings& settings,
                      Renderer renderer = Renderer::ray);

// frameHash for many frames of one job: what every frame shares (the models section, the
// objects, the settings) is written out once, not once a frame. Keeps `table` referenced.
class FrameHasher {
 public:
  FrameHasher(const table::Table& table, const RenderSettings& settings, Renderer renderer);
  std::string operator()(int frame) const;

 private:
  const table::Table& table_;
  std::string head_, adaptive_, models_;
};

// XXH3-128 of bytes as 32 hex digits: what fileHash gives for a file holding them.
std::string bytesHash(std::string_view bytes);

// XXH3-128 of a file's bytes as 32 hex digits; empty when it cannot be read.
std::string fileHash(const std::filesystem::path& path);

// Whether `path` holds frame `frame` rendered from content hash `hash`, intact: the
// manifest's entry for the file names both and its bytes still hash to what was written.
// What --skip-existing skips, and what `ctl farm` counts as done.
bool frameUpToDate(const Manifest& manifest, const std::filesystem::path& path, int frame,
                   const std::string& hash);

struct JobOptions {
  std::vector<int> frames;  // in order
  std::string pattern;      // output file pattern
  RenderSettings settings;  // the wire frame uses only the size
  Renderer renderer = Renderer::ray;
  bool skipExisting = false;
  // Frame-to-frame reuse (runtime/trace/frame_reuse.h): a ray-traced frame copies the
  // pixels a key frame vouches for. The pictures are the same either way; off, every
  // pixel of every frame is traced (`ctl render --no-reuse`).
  bool reuse = true;
  // How many frames ahead a traced pixel's rays are checked against: a pixel that
  // nothing comes near is traced again after this many (measured in docs/render.md).
  int reuseHorizon = 64;
};

struct FrameReport {
  int frame = 0;
  std::string file;
  bool skipped = false;
  double seconds = 0;              // the whole frame: scene, tracing, encoding, manifest
  double encodeSeconds = 0;        // writing the image file
  std::uint64_t rays = 0;          // the ray tracer's; 0 for the wire frame
  std::uint64_t reusedPixels = 0;  // copied from a key frame (JobOptions::reuse)
};

struct JobSummary {
  enum class Failure { none, scene, write } failure = Failure::none;
  std::string error;
  int rendered = 0, skipped = 0;
  double seconds = 0, encodeSeconds = 0;
  std::uint64_t rays = 0;
  std::uint64_t reusedPixels = 0;  // copied from earlier frames, over the whole job
  double renderSeconds = 0;                               // the rendered frames' share of `seconds`
};

// Renders (or skips) each frame in turn, calling `progress` after each with the count done
// so far. Stops at the first failure.
JobSummary runRenderJob(const table::Table& table, const JobOptions& options,
                        const std::function<void(const FrameReport&, size_t done)>& progress = {});

}  // namespace ctl::runtime
