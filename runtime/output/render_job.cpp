#include "runtime/output/render_job.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "base/atomic_write.h"
#include "base/integer.h"
#include "runtime/image/image_io.h"
#include "runtime/output/runtime.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/wire/wire.h"

namespace ctl::runtime {
namespace fs = std::filesystem;
namespace {

std::string hex(XXH128_hash_t h) {
  return fmt::format("{:016x}{:016x}", h.high64, h.low64);
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::optional<Shard> parseShard(std::string_view spec, std::string& error) {
  size_t slash = spec.find('/');
  int i = 0, n = 0;
  if (slash == std::string_view::npos || !base::parseUnsignedInt(spec.substr(0, slash), i) ||
      !base::parseUnsignedInt(spec.substr(slash + 1), n) || n < 1 || i < 1 || i > n) {
    error = fmt::format("bad shard '{}': write i/n with 1 <= i <= n (--shard 2/8)", spec);
    return std::nullopt;
  }
  return Shard{i, n};
}

std::vector<int> shardOf(const std::vector<int>& frames, Shard s) {
  std::vector<int> out;
  for (size_t k = size_t(s.index - 1); k < frames.size(); k += size_t(s.count))
    out.push_back(frames[k]);
  return out;
}

int samplesPerAxis(int samples) {
  return std::max(1, int(std::lround(std::sqrt(double(std::max(samples, 1))))));
}

RenderSettings renderSettingsFor(const table::Table& t, int width, int samples) {
  RenderSettings rs;
  rs.width = width > 0 ? width : t.width;
  rs.height = imageHeight(t, rs.width);
  rs.samplesPerAxis = samplesPerAxis(samples > 0 ? samples : t.models.render.samples);
  rs.maxDepth = t.models.render.maxDepth;
  return rs;
}

std::optional<Renderer> rendererNamed(std::string_view name) {
  if (name == "ray") return Renderer::ray;
  if (name == "wire") return Renderer::wire;
  return std::nullopt;
}

const char* rendererName(Renderer r) {
  return r == Renderer::wire ? "wire" : "ray";
}

std::string frameHash(const table::Table& t, int frame, const RenderSettings& rs, Renderer r) {
  std::string text = fmt::format(
      "ctl-frame 1\nrenderer {} {}\nsize {} {} samples {} depth {} seed {} min_weight {} tile {}\n"
      "field {}:{}\ncamera {}\n",
      rendererVersion(), rendererName(r), rs.width, rs.height, rs.samplesPerAxis, rs.maxDepth,
      rs.seed, table::formatNumber(rs.minWeight * 1e6), rs.tileSize, t.fieldH, t.fieldW,
      cameraAt(t, frame));
  for (const auto& o : t.objects)
    text += fmt::format("object {} {} {} {}\n", o.code, table::kindName(o.kind), o.name, o.model);
  text += table::writeModels(t);
  for (const auto& row : rowsAt(t, frame)) text += table::writeRow(t, row);
  return hex(XXH3_128bits(text.data(), text.size()));
}

std::string fileHash(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    if (in.gcount() > 0) XXH3_128bits_update(state, buf, size_t(in.gcount()));
  }
  const bool ok = in.eof() && !in.bad();
  const XXH128_hash_t h = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  return ok ? hex(h) : "";
}

bool frameUpToDate(const Manifest& m, const fs::path& path, int frame, const std::string& hash) {
  auto e = m.find(path.filename().string());
  return e != m.end() && e->second.frame == frame && e->second.hash == hash &&
         fileHash(path) == e->second.fileHash;
}

JobSummary runRenderJob(const table::Table& t, const JobOptions& o,
                        const std::function<void(const FrameReport&, size_t)>& progress) {
  JobSummary sum;
  const auto job0 = std::chrono::steady_clock::now();
  // A tall field makes a tall frame (`field 1000:1` at width 16384 is 16384×16384000):
  // refused by its size, not by an allocation failing.
  if (std::uint64_t(o.settings.width) * std::uint64_t(o.settings.height) > kMaxFramePixels) {
    sum.failure = JobSummary::Failure::scene;
    sum.error = fmt::format(
        "a frame would be {}×{} pixels (width {}, field {}:{}), more than {} pixels "
        "(docs/limits.md)",
        o.settings.width, o.settings.height, o.settings.width, t.fieldH, t.fieldW, kMaxFramePixels);
    return sum;
  }
  std::optional<TableScenes> scenes;
  try {
    scenes = prepareScenes(t);
  } catch (const std::exception& e) {
    sum.failure = JobSummary::Failure::scene;
    sum.error = e.what();
    return sum;
  }
  std::map<fs::path, Manifest> manifests;  // read once per folder
  for (size_t k = 0; k < o.frames.size(); ++k) {
    const int frame = o.frames[k];
    const auto t0 = std::chrono::steady_clock::now();
    FrameReport rep;
    rep.frame = frame;
    rep.file = framePath(o.pattern, frame);
    const fs::path path(rep.file);
    const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
    const std::string hash = frameHash(t, frame, o.settings, o.renderer);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      sum.failure = JobSummary::Failure::write;
      sum.error = fmt::format("cannot create the folder '{}': {}", dir.string(), ec.message());
      break;
    }
    if (o.skipExisting) {
      auto [it, added] = manifests.try_emplace(dir);
      if (added) it->second = readManifest(dir);
      if (frameUpToDate(it->second, path, frame, hash)) {
        rep.skipped = true;
        rep.seconds = since(t0);
        ++sum.skipped;
        if (progress) progress(rep, k + 1);
        continue;
      }
    }
    try {
      const Scene scene = sceneAt(*scenes, frame);
      Image image;
      if (o.renderer == Renderer::wire) {
        WireSettings ws;
        ws.width = o.settings.width;
        ws.height = o.settings.height;
        ws.background = scene.background;
        image = renderWire(scene, ws);
      } else {
        const Tracer tracer(scene);
        RenderStats stats;
        image = tracer.render(o.settings, &stats);
        rep.rays = stats.rays;
      }
      base::removeStaleTemporaries(path);
      const auto e0 = std::chrono::steady_clock::now();
      const ImageIoResult written = writeImage(path, image);
      rep.encodeSeconds = since(e0);
      if (!written) {
        sum.failure = JobSummary::Failure::write;
        sum.error = written.error;
        break;
      }
      // Recorded only once the file on disk is the whole of what was written: a frame in
      // the manifest is never a short or empty file that --skip-existing would keep.
      std::error_code sizeError;
      const std::uintmax_t onDisk = fs::file_size(path, sizeError);
      if (sizeError || onDisk != written.bytes) {
        sum.failure = JobSummary::Failure::write;
        sum.error = sizeError ? fmt::format("cannot write '{}': {}", rep.file, sizeError.message())
                              : fmt::format(
                                    "cannot write '{}': {} bytes were written, {} are "
                                    "there; not recorded in the manifest",
                                    rep.file, written.bytes, onDisk);
        break;
      }
    } catch (const std::exception& e) {
      sum.failure = JobSummary::Failure::scene;
      sum.error = fmt::format("frame {}: {}", frame, e.what());
      break;
    }
    ManifestEntry entry{frame, hash, fileHash(path), path.filename().string()};
    std::string error;
    if (!recordFrame(dir, entry, error)) {
      sum.failure = JobSummary::Failure::write;
      sum.error = error;
      break;
    }
    rep.seconds = since(t0);
    ++sum.rendered;
    sum.rays += rep.rays;
    sum.encodeSeconds += rep.encodeSeconds;
    sum.renderSeconds += rep.seconds;
    if (progress) progress(rep, k + 1);
  }
  sum.seconds = since(job0);
  return sum;
}

}  // namespace ctl::runtime
