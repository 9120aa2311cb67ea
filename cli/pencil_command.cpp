// ctl pencil FILE --camera NAME [--cast NAME] [--frames A-B] [--every N] [--width W]
//            -o out/pencil.####.png: the pencil test (SPEC §9, thesis §4.3.2,
// runtime/wire/pencil.h), wire frames of the set and one cast member seen from one camera.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "cli/command.h"
#include "runtime/image/frame_pattern.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/wire/pencil.h"
#include "table/limits.h"

namespace ctl::cli {
namespace {

struct PencilArgs {
  std::string file, cast, camera, frames, output;
  int every = 1;
  int width = 0;
};

// The per-frame scenes: the set's models and the cast member `cast` alone (none when
// empty), seen from `camera` (scene_from_table's FrameView). Keeps a pointer to `table`.
runtime::PencilSceneSource tableSceneSource(const table::Table& table, int camera, int cast) {
  auto scenes = std::make_shared<runtime::TableScenes>(runtime::prepareScenes(table));
  runtime::FrameView view;
  view.camera = camera;
  view.allCast = false;
  view.onlyCast = cast;
  return [scenes, view](int frame, std::string& error) -> std::optional<runtime::Scene> {
    try {
      return runtime::sceneAt(*scenes, frame, view);
    } catch (const std::exception& e) {
      error = e.what();
      return std::nullopt;
    }
  };
}

const table::ObjectInfo* findObject(const table::Table& t, const std::string& name) {
  for (const auto& o : t.objects)
    if (o.name == name) return &o;
  return nullptr;
}

std::string namesOfKind(const table::Table& t, table::ObjectKind k) {
  std::string out;
  for (const auto& o : t.objects)
    if (o.kind == k) out += (out.empty() ? "" : ", ") + o.name;
  return out.empty() ? "none" : out;
}

int run(const PencilArgs& a, const Common& common) {
  if (!runtime::hasFrameField(a.output))
    return usage(common, fmt::format("-o '{}': the output needs a frame number field: write {}",
                                     a.output, runtime::kFrameFieldForms));
  if (a.every < 1) return usage(common, "--every: at least 1");
  if (a.width != 0 && (a.width < table::kMinWidth || a.width > table::kMaxWidth))
    return usage(common,
                 fmt::format("--width: {} to {} pixels", table::kMinWidth, table::kMaxWidth));
  int status = kOk;
  auto t = loadTable(a.file, common, status);
  if (!t) return status;
  const table::ObjectInfo* cam = findObject(*t, a.camera);
  if (!cam || cam->kind != table::ObjectKind::Camera)
    return usage(common, fmt::format("--camera '{}': no such camera in '{}' (cameras: {})",
                                     a.camera, a.file, namesOfKind(*t, table::ObjectKind::Camera)));
  int castCode = 0;
  if (!a.cast.empty()) {
    const table::ObjectInfo* c = findObject(*t, a.cast);
    if (!c || c->kind != table::ObjectKind::Cast)
      return usage(common, fmt::format("--cast '{}': no such cast member in '{}' (cast: {})",
                                       a.cast, a.file, namesOfKind(*t, table::ObjectKind::Cast)));
    castCode = c->code;
  }
  runtime::PencilRequest req;
  req.first = t->firstFrame;
  req.last = t->lastFrame;
  if (!a.frames.empty()) {
    std::vector<int> frames;
    if (int rc = framesOption(common, a.frames, frames); rc != kOk) return rc;
    req.first = frames.front(), req.last = frames.back();
    if (!contiguous(frames)) {
      if (a.every != 1) return usage(common, "--every: not with a --frames list that has steps");
      req.frames = std::move(frames);
    }
    if (req.first < t->firstFrame || req.last > t->lastFrame)
      return usage(common, fmt::format("--frames '{}': the scene runs from frame {} to {}",
                                       a.frames, t->firstFrame, t->lastFrame));
  }
  req.every = a.every;
  req.output = a.output;
  req.style.width = a.width > 0 ? a.width : t->width;
  req.style.height = std::max(1, int(std::lround(double(req.style.width) * t->fieldH / t->fieldW)));

  std::optional<runtime::PencilSceneSource> source;
  try {
    source = tableSceneSource(*t, cam->code, castCode);
  } catch (const std::exception& e) {
    report(common, "error") << fmt::format("{}; nothing was written\n", e.what());
    return kScriptError;
  }
  const runtime::PencilResult r = runtime::runPencil(req, *source);
  if (!r.ok) {
    report(common, "error") << r.error << "\n";
    return kWriteError;
  }
  std::cerr << fmt::format("{} pencil frames written ({}-{} every {})\n", r.written.size(),
                           req.first, req.last, req.every);
  return kOk;
}

}  // namespace

Command addPencilCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "pencil", "Pencil test: wire frames of the set and one cast member from one camera");
  auto a = std::make_shared<PencilArgs>();
  sub->add_option("FILE", a->file, "A script or an animation table")->required();
  sub->add_option("--camera", a->camera, "The camera to look through")->required();
  sub->add_option("--cast", a->cast, "The cast member to draw (default: none, the set alone)");
  sub->add_option("--frames", a->frames,
                  "Frames: 1-90, 1..90, 1-90x2 or a list like 1-10,20 (default: the whole scene)");
  sub->add_option("--every", a->every, "Draw only every n-th frame, so the timing reads right")
      ->default_str("1");
  sub->add_option("--width", a->width, "Frame width in pixels (default: the scene's)");
  sub->add_option("-o,--output", a->output, "Frame pattern, like out/pencil.####.png")->required();
  sub->footer(
      "Examples:\n  ctl pencil examples/procession.ctl --camera main --cast chief --every 4 -o "
      "out/pencil.####.png");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
