#include "runtime/output/render_job.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>
#include <unistd.h>
#include <xxhash.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "base/atomic_write.h"
#include "base/integer.h"
#include "runtime/image/image_io.h"
#include "runtime/output/runtime.h"
#include "runtime/trace/frame_reuse.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/trace_resources.h"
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

FrameHasher::FrameHasher(const table::Table& t, const RenderSettings& rs, Renderer r) : table_(t) {
  head_ = fmt::format(
      "ctl-frame 1\nrenderer {} {}\nsize {} {} samples {} depth {} seed {} min_weight {} tile {}\n"
      "field {}:{}\n",
      rendererVersion(), rendererName(r), rs.width, rs.height, rs.samplesPerAxis, rs.maxDepth,
      rs.seed, table::formatNumber(rs.minWeight * 1e6), rs.tileSize, t.fieldH, t.fieldW);
  // Only when on, so frames rendered before --adaptive existed keep their hashes.
  if (rs.adaptive && rs.samplesPerAxis > 1)
    adaptive_ = fmt::format("adaptive {}\n", table::formatNumber(rs.adaptiveThreshold));
  for (const auto& o : t.objects)
    models_ +=
        fmt::format("object {} {} {} {}\n", o.code, table::kindName(o.kind), o.name, o.model);
  models_ += table::writeModels(t);
}

std::string FrameHasher::operator()(int frame) const {
  // Streamed: the same digest as of the texts one after another.
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  const auto add = [&](const std::string& text) {
    XXH3_128bits_update(state, text.data(), text.size());
  };
  add(head_);
  add(fmt::format("camera {}\n", cameraAt(table_, frame)));
  add(adaptive_);
  add(models_);
  for (const auto& row : rowsAt(table_, frame)) add(table::writeRow(table_, row));
  const XXH128_hash_t h = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  return hex(h);
}

std::string frameHash(const table::Table& t, int frame, const RenderSettings& rs, Renderer r) {
  return FrameHasher(t, rs, r)(frame);
}

std::string bytesHash(std::string_view bytes) {
  return hex(XXH3_128bits(bytes.data(), bytes.size()));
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

namespace {

// One frame on its way through runRenderJob's pipeline.
struct FrameWork {
  size_t index = 0;
  FrameReport rep;
  fs::path path, dir;
  std::string hash;
  Image image;
  std::string bytes;                       // the encoded file
  std::unique_ptr<base::AtomicFile> file;  // its temporary, written and synced
  JobSummary::Failure failure = JobSummary::Failure::none;
  std::string error;
  bool skipped() const { return rep.skipped; }
  void fail(JobSummary::Failure f, std::string why) {
    failure = f;
    error = std::move(why);
  }
};

}  // namespace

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
  const FrameHasher hasher(t, o.settings, o.renderer);
  std::map<fs::path, Manifest> manifests;  // read once per folder
  // Frame N is encoded and written while frame N+1 renders: a pipeline of
  //   plan (in order) → render (in order; the tracer is parallel inside) →
  //   encode (frames in parallel) → write and record (in order).
  // Frames are written and recorded in the list's order, and the first failure in that
  // order ends the job: frames after it that are under way are dropped unwritten.
  std::atomic<size_t> firstFailure{o.frames.size()};
  const auto failed = [&](const FrameWork& w) { return w.index > firstFailure.load(); };
  const auto noteFailure = [&](FrameWork& w, JobSummary::Failure f, std::string why) {
    w.fail(f, std::move(why));
    size_t seen = firstFailure.load();
    while (w.index < seen && !firstFailure.compare_exchange_weak(seen, w.index)) {
    }
  };
  // The renames and the manifest lines are made durable a folder at a time: at the end of
  // the job and at least every second, not once a frame. A crash before that loses only
  // frames that --skip-existing renders again: a skip re-hashes the file against its
  // manifest line, and a file's bytes are synced before its rename.
  std::set<std::pair<fs::path, fs::path>> unsynced;  // (renamed in, the manifest's folder)
  auto lastSync = std::chrono::steady_clock::now();
  const auto syncFolders = [&]() -> std::string {
    std::string error;
    for (const auto& [renamedIn, manifestIn] : unsynced) {
      if (base::WriteResult r = base::syncFolder(renamedIn); !r && error.empty()) error = r.error;
      std::string why;
      if (!syncManifest(manifestIn, why) && error.empty()) error = why;
    }
    unsynced.clear();
    lastSync = std::chrono::steady_clock::now();
    return error;
  };
  const auto syncWhenDue = [&] {
    if (since(lastSync) < 1.0) return;
    if (std::string error = syncFolders(); !error.empty())
      throw std::runtime_error(error);  // ends the job as a write failure
  };
  using Work = std::shared_ptr<FrameWork>;
  size_t next = 0;
  const auto plan = [&](tbb::flow_control& fc) -> Work {
    if (next >= o.frames.size() || next > firstFailure.load()) {
      fc.stop();
      return {};
    }
    auto w = std::make_shared<FrameWork>();
    w->index = next++;
    const auto t0 = std::chrono::steady_clock::now();
    const int frame = o.frames[w->index];
    w->rep.frame = frame;
    w->rep.file = framePath(o.pattern, frame);
    w->path = fs::path(w->rep.file);
    w->dir = w->path.parent_path().empty() ? fs::path(".") : w->path.parent_path();
    w->hash = hasher(frame);
    std::error_code ec;
    fs::create_directories(w->dir, ec);
    if (ec) {
      noteFailure(*w, JobSummary::Failure::write,
                  fmt::format("cannot create the folder '{}': {}", w->dir.string(), ec.message()));
    } else if (o.skipExisting) {
      auto [it, added] = manifests.try_emplace(w->dir);
      if (added) it->second = readManifest(w->dir);
      w->rep.skipped = frameUpToDate(it->second, w->path, frame, w->hash);
    }
    w->rep.seconds = since(t0);
    return w;
  };
  // Frame reuse (frame_reuse.h): the pixels carried from frame to frame, and the scenes
  // of the frames from the one being drawn to reuseHorizon after it (list positions
  // sceneFrom, sceneFrom + 1, ...). Frames are drawn one at a time in the list's order
  // (the tracer is parallel inside).
  ReusableFrame kept;
  std::deque<std::optional<Scene>> ahead;  // nullopt: that frame's scene fails
  size_t sceneFrom = 0;
  const size_t horizon = static_cast<size_t>(std::max(o.reuseHorizon, 0));
  const auto sceneOf = [&](size_t index) -> const Scene& {
    while (!ahead.empty() && sceneFrom < index) {
      ahead.pop_front();
      ++sceneFrom;
    }
    if (ahead.empty()) sceneFrom = index;
    const size_t last = std::min(index + horizon, o.frames.size() - 1);
    while (sceneFrom + ahead.size() <= last) {
      const int frame = o.frames[sceneFrom + ahead.size()];
      try {
        ahead.push_back(sceneAt(*scenes, frame));
      } catch (const std::exception&) {  // reported when that frame is drawn, as its own
        ahead.push_back(std::nullopt);
      }
    }
    std::optional<Scene>& now = ahead[index - sceneFrom];
    if (!now) now = sceneAt(*scenes, o.frames[index]);  // throws this frame's error
    return *now;
  };
  // One Embree device and each texture read once, for all the job's traced frames (made
  // by the first: draw runs in frame order, one frame at a time, for the ray tracer).
  std::unique_ptr<TraceResources> resources;
  const auto draw = [&](Work w) -> Work {
    if (w->skipped() || w->failure != JobSummary::Failure::none || failed(*w)) return w;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (o.renderer == Renderer::wire) {
        const Scene scene = sceneAt(*scenes, w->rep.frame);
        WireSettings ws;
        ws.width = o.settings.width;
        ws.height = o.settings.height;
        ws.background = scene.background;
        w->image = renderWire(scene, ws);
      } else {
        RenderStats stats;
        if (!resources) resources = std::make_unique<TraceResources>();
        if (o.reuse) {
          const Scene& scene = sceneOf(w->index);
          std::vector<const Scene*> later;
          // Up to the first frame whose scene fails: nothing is vouched for past it.
          for (size_t k = w->index + 1; k < sceneFrom + ahead.size() && ahead[k - sceneFrom]; ++k)
            later.push_back(&*ahead[k - sceneFrom]);
          const int at = static_cast<int>(w->index);
          w->image = Tracer(scene, watchFor(scene, at, later), resources.get())
                         .render(o.settings, &stats, &kept, at);
        } else {
          w->image = Tracer(sceneAt(*scenes, w->rep.frame), Watch{}, resources.get())
                         .render(o.settings, &stats);
        }
        w->rep.rays = stats.rays;
        w->rep.reusedPixels = stats.reusedPixels;
      }
    } catch (const std::exception& e) {
      noteFailure(*w, JobSummary::Failure::scene,
                  fmt::format("frame {}: {}", w->rep.frame, e.what()));
    }
    w->rep.seconds += since(t0);
    return w;
  };
  const auto encode = [&](Work w) -> Work {
    if (w->skipped() || w->failure != JobSummary::Failure::none || failed(*w)) return w;
    const auto t0 = std::chrono::steady_clock::now();
    std::string error;
    try {
      std::optional<std::string> bytes =
          encodeImage(w->path, w->image, error,
                      o.renderer == Renderer::wire ? Picture::lines : Picture::shaded);
      if (bytes) {
        w->bytes = std::move(*bytes);
        // The temporary written and fsync'd here, frames side by side (the fsync is the
        // disk's latency); the rename waits for the frame's turn. Uncommitted (a frame
        // before it failed), it is removed.
        w->file = std::make_unique<base::AtomicFile>(w->path);
        base::WriteResult r = w->file->open();
        if (r) r = w->file->write(w->bytes);
        if (r) r = w->file->sync();
        if (!r) noteFailure(*w, JobSummary::Failure::write, std::move(r.error));
      } else {
        noteFailure(*w, JobSummary::Failure::write, std::move(error));
      }
    } catch (const std::exception& e) {
      noteFailure(*w, JobSummary::Failure::write,
                  fmt::format("cannot write '{}': {}", w->rep.file, e.what()));
    }
    w->image = Image{};
    w->rep.encodeSeconds = since(t0);
    w->rep.seconds += w->rep.encodeSeconds;
    return w;
  };
  const auto finish = [&](Work w) {
    if (sum.failure != JobSummary::Failure::none) return;  // an earlier frame failed
    if (w->failure != JobSummary::Failure::none) {
      sum.failure = w->failure;
      sum.error = w->error;
      return;
    }
    FrameReport& rep = w->rep;
    if (rep.skipped) {
      ++sum.skipped;
      if (progress) progress(rep, w->index + 1);
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    base::removeStaleTemporaries(w->path);
    if (base::WriteResult written = w->file->commit(/*syncFolder=*/false); !written) {
      noteFailure(*w, JobSummary::Failure::write, written.error);
    } else {
      // Recorded only once the file on disk is the whole of what was written: a frame in
      // the manifest is never a short or empty file that --skip-existing would keep.
      std::error_code sizeError;
      const std::uintmax_t onDisk = fs::file_size(w->path, sizeError);
      if (sizeError || onDisk != w->bytes.size()) {
        noteFailure(*w, JobSummary::Failure::write,
                    sizeError ? fmt::format("cannot write '{}': {}", rep.file, sizeError.message())
                              : fmt::format("cannot write '{}': {} bytes were written, {} are "
                                            "there; not recorded in the manifest",
                                            rep.file, w->bytes.size(), onDisk));
      } else {
        // The file's hash is of the bytes in memory that were just written whole.
        ManifestEntry entry{rep.frame, w->hash, bytesHash(w->bytes), w->path.filename().string()};
        std::string error;
        if (!recordFrame(w->dir, entry, error, /*sync=*/false))
          noteFailure(*w, JobSummary::Failure::write, error);
        else
          unsynced.insert({w->file->folder(), w->dir});
        syncWhenDue();
      }
    }
    const double writing = since(t0);
    rep.encodeSeconds += writing;
    rep.seconds += writing;
    if (w->failure != JobSummary::Failure::none) {
      sum.failure = w->failure;
      sum.error = w->error;
      return;
    }
    ++sum.rendered;
    sum.rays += rep.rays;
    sum.reusedPixels += rep.reusedPixels;
    sum.encodeSeconds += rep.encodeSeconds;
    sum.renderSeconds += rep.seconds;
    if (progress) progress(rep, w->index + 1);
  };
  // Enough frames under way for every thread to encode one while one renders.
  const size_t tokens = size_t(std::max(2, tbb::this_task_arena::max_concurrency() + 1));
  // A wire frame is drawn on one thread, so wire frames draw side by side; the tracer is
  // parallel inside, one frame at a time.
  const auto drawMode =
      o.renderer == Renderer::wire ? tbb::filter_mode::parallel : tbb::filter_mode::serial_in_order;
  try {
    tbb::parallel_pipeline(
        tokens, tbb::make_filter<void, Work>(tbb::filter_mode::serial_in_order, plan) &
                    tbb::make_filter<Work, Work>(drawMode, draw) &
                    tbb::make_filter<Work, Work>(tbb::filter_mode::parallel, encode) &
                    tbb::make_filter<Work, void>(tbb::filter_mode::serial_in_order, finish));
  } catch (const std::exception& e) {  // a manifest read, a progress callback
    if (sum.failure == JobSummary::Failure::none) {
      sum.failure = JobSummary::Failure::write;
      sum.error = e.what();
    }
  }
  if (std::string error = syncFolders();
      !error.empty() && sum.failure == JobSummary::Failure::none) {
    sum.failure = JobSummary::Failure::write;
    sum.error = error;
  }
  sum.seconds = since(job0);
  return sum;
}

}  // namespace ctl::runtime
