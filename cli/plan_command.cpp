// ctl plan FILE [--frames A-B] [--width W] [--view fit|set] [--label-every N] [--underlay
// wire|ray|none] -o plan.png: the plan view (SPEC §9, runtime/wire/plan_view.h), Controller's main
// screen, as a picture.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "compiler/plan/plan.h"
#include "compiler/plan/track_def.h"
#include "runtime/image/image_io.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/tracer.h"
#include "runtime/wire/plan_view.h"

namespace ctl::cli {
namespace {

struct PlanArgs {
  std::string file, output, frames, view = "fit", underlay = "wire";
  int width = 1024;
  int labelEvery = 0;
};

// The set as the plan's underlay: the table's static models with the set's lights and
// background (scene_from_table, as `ctl render` builds frames), no cast.
runtime::Scene setUnderlay(const table::Table& t, int frame) {
  const runtime::TableScenes scenes = runtime::prepareScenes(t);
  runtime::FrameView setOnly;
  setOnly.allCast = false;
  if (runtime::cameraAt(t, frame)) return runtime::sceneAt(scenes, frame, setOnly);
  runtime::Scene s;  // no camera to build a frame around: the models alone
  s.models = scenes.models;
  s.instances = scenes.staticInstances;
  s.background = {t.models.stage.background[0], t.models.stage.background[1],
                  t.models.stage.background[2]};
  return s;
}

bool sameRange(const SourceRange& a, const SourceRange& b) {
  return a.file == b.file && a.line == b.line && a.col == b.col;
}

// The keyed frames of each object: where a motion segment, a key or a heading mode
// takes over (a new statement decides the value, or the same one decides it differently).
std::map<int, std::vector<int>> keyedFrames(const Provenance& prov) {
  static const char* params[] = {"position", "height",    "heading", "tilt",
                                 "zoom",     "intensity", "screen"};
  std::map<int, std::vector<int>> out;
  for (const auto& [code, byParam] : prov.objects) {
    auto& frames = out[code];
    for (const char* name : params) {
      auto it = byParam.find(name);
      if (it == byParam.end()) continue;
      const auto& o = it->second;
      for (size_t i = 1; i < o.size(); ++i)
        if (o[i].source != o[i - 1].source || !sameRange(o[i].at, o[i - 1].at))
          frames.push_back(prov.firstFrame + int(i));
    }
    std::sort(frames.begin(), frames.end());
    frames.erase(std::unique(frames.begin(), frames.end()), frames.end());
  }
  return out;
}

// The track a path rides: its own, or (a procession, §5.4.3) its leader's.
std::string trackOf(const Program& p, const decl::Path& path, int depth = 0) {
  if (path.follows.empty() || depth > 64) return path.track;
  for (const auto& other : p.paths)
    if (other.object == path.follows) return trackOf(p, other, depth + 1);
  return path.track;
}

std::vector<runtime::PlanTrack> planTracks(const Program& p, const table::Table& t) {
  std::map<std::string, int> codes;
  for (const auto& o : t.objects) codes[o.name] = o.code;
  std::vector<runtime::PlanTrack> out;
  for (const auto& [name, def] : p.tracks) {
    auto track = evaluateTrack(def);
    if (!track) continue;  // the planner reported it
    runtime::PlanTrack pt;
    pt.name = name;
    pt.points = track->points;
    pt.closed = track->closed;
    if (track->spline) pt.controlVertices = track->spline->vertices;
    // Leaders first, then followers, in script order.
    for (int followers = 0; followers < 2; ++followers)
      for (const auto& path : p.paths)
        if (path.follows.empty() == (followers == 0) && trackOf(p, path) == name &&
            codes.count(path.object))
          pt.riders.push_back(codes[path.object]);
    out.push_back(std::move(pt));
  }
  return out;
}

int run(const PlanArgs& a, const Common& common) {
  std::optional<int> first, last;
  std::vector<int> frames;
  if (!a.frames.empty()) {
    if (int rc = framesOption(common, a.frames, frames); rc != kOk) return rc;
    first = frames.front(), last = frames.back();
    if (contiguous(frames)) frames.clear();
  }
  if (a.width < 64 || a.width > 8192) return usage(common, "--width: between 64 and 8192 pixels");
  if (a.labelEvery < 0) return usage(common, "--label-every: a frame count, 0 for none");

  std::string text;
  if (int rc = readInput(common, a.file, text); rc != kOk) return rc;
  SourceSet sources;
  Provenance prov;
  std::optional<Program> program;
  std::optional<table::Table> table;
  if (text.rfind("ctl-table ", 0) == 0) {
    int status = kOk;
    table = loadTable(a.file, common, status);
    if (!table) return status;
    report(common, "note")
        << "an animation table holds no tracks; the plan shows the set, "
           "frame locations and headings only (give the script for the tracks)\n";
  } else {
    Diagnostics diags(diagOptions(common));
    program = checkText(a.file, std::move(text), sources, diags, {common.includes});
    if (program) table = plan(*program, diags, &prov);
    diags.print(std::cerr);
    if (!table || diags.hasErrors()) return kScriptError;
  }

  const table::Stage& stage = table->models.stage;
  const bool hasSet = table->set != "-";
  std::vector<runtime::PlanTrack> tracks;
  if (program) tracks = planTracks(*program, *table);

  runtime::PlanRequest req;
  req.first = first, req.last = last;
  req.frames = frames;
  req.labelEvery = a.labelEvery;
  if (program) req.labelFrames = keyedFrames(prov);
  const bool parallel = hasSet && stage.parallelPlan;
  const double ground = hasSet ? stage.ground : 0.0;
  if (a.view == "set") {
    req.projection.parallel = parallel;
    req.projection.ground = ground;
    req.projection.height = hasSet ? stage.viewerHeight : 20.0;
    req.projection.size = a.width;
  } else {
    std::vector<glm::dvec2> extra;
    for (const auto& m : stage.models) extra.push_back({m.at[0], m.at[2]});
    req.projection =
        runtime::fitPlan(*table, tracks, first, last, parallel, ground, a.width, extra);
  }
  if (a.underlay == "ray" && req.projection.parallel)
    return usage(common,
                 "--underlay ray: the set's plan is parallel, and the tracer's camera is a "
                 "perspective one; use --underlay wire");
  runtime::Scene underlay;
  runtime::Image underlayImage;
  if (hasSet && a.underlay != "none") {
    try {
      underlay = setUnderlay(*table, first.value_or(table->firstFrame));
    } catch (const std::exception& e) {
      report(common, "error") << fmt::format("the set's models: {}\n", e.what());
      return kScriptError;
    }
    if (a.underlay == "wire") {
      req.underlay = &underlay;
    } else {
      underlay.camera = runtime::planCamera(req.projection);
      runtime::RenderSettings rs;
      rs.width = rs.height = req.projection.size;
      rs.samplesPerAxis = 1;
      underlayImage = runtime::render(underlay, rs);
      req.underlayImage = &underlayImage;
    }
  }
  req.subtitle = hasSet ? fmt::format("set {}, {} plan, viewer height {:.4g}", table->set,
                                      parallel ? "parallel" : "perspective", req.projection.height)
                        : fmt::format("no set, plan from height {:.4g}", req.projection.height);
  if (a.view == "fit") req.subtitle += " (fitted)";

  runtime::PlanLayout layout;
  const runtime::Image image = runtime::renderPlan(*table, tracks, req, &layout);
  for (const auto& w : layout.warnings) report(common, "warning") << w << "\n";
  return writeOutputImage(common, a.output, image);
}

}  // namespace

std::string writePlanView(const Program& program, const table::Table& t, const Provenance& prov,
                          const std::string& path, int width) {
  const table::Stage& stage = t.models.stage;
  const bool hasSet = t.set != "-";
  const std::vector<runtime::PlanTrack> tracks = planTracks(program, t);
  runtime::PlanRequest req;
  req.labelFrames = keyedFrames(prov);
  std::vector<glm::dvec2> extra;
  for (const auto& m : stage.models) extra.push_back({m.at[0], m.at[2]});
  const bool parallel = hasSet && stage.parallelPlan;
  req.projection = runtime::fitPlan(t, tracks, std::nullopt, std::nullopt, parallel,
                                    hasSet ? stage.ground : 0.0, width, extra);
  runtime::Scene underlay;
  if (hasSet) {
    try {
      underlay = setUnderlay(t, t.firstFrame);
    } catch (const std::exception& e) {
      return fmt::format("the set's models: {}", e.what());
    }
    req.underlay = &underlay;
  }
  req.subtitle =
      hasSet ? fmt::format("set {}, {} plan (fitted)", t.set, parallel ? "parallel" : "perspective")
             : "no set (fitted)";
  makeParentFolder(path);
  if (auto r =
          runtime::writeImage(path, runtime::renderPlan(t, tracks, req), runtime::Picture::lines);
      !r)
    return r.error;
  return "";
}

Command addPlanCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "plan", "Draw the plan view: the set from above with tracks, frame locations and headings");
  auto a = std::make_shared<PlanArgs>();
  sub->add_option("FILE", a->file, "A script (or an animation table: frame locations only)")
      ->required();
  sub->add_option("--frames", a->frames,
                  "Frames: 1-90, 1..90, 1-90x2 or a list like 1-10,20 (default: the whole scene)");
  sub->add_option("--width", a->width, "Width (and height) of the plan square in pixels")
      ->default_str("1024");
  sub->add_option("--view", a->view,
                  "fit: take in every track and frame location; set: the set's own field "
                  "(its viewer height over the origin, §2.4.1)")
      ->check(CLI::IsMember({"fit", "set"}))
      ->default_str("fit");
  sub->add_option("--label-every", a->labelEvery,
                  "Also number every n-th frame (keyed frames are always numbered)");
  sub->add_option("--underlay", a->underlay,
                  "The set's models under the tracks: wire, ray (ray traced from the plan's "
                  "viewer; perspective plans) or none")
      ->check(CLI::IsMember({"wire", "ray", "none"}))
      ->default_str("wire");
  sub->add_option("-o,--output", a->output, "Image to write (.png, .tif, .jpg, .exr)")->required();
  sub->footer(
      "Examples:\n  ctl plan examples/procession.ctl -o out/plan.png\n  ctl plan "
      "examples/hit-the-show/alien.ctl --frames 1-90 --underlay none -o out/plan.png");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
