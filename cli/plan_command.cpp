// ctl plan FILE [--frames A-B] [--width W] [--view fit|set] [--label-every N] -o plan.png:
// the plan view (SPEC §9, runtime/plan_view.h), Controller's main screen, as a picture.
#include <fmt/format.h>

#include <glm/gtc/matrix_transform.hpp>
#include <iostream>

#include "cli/command.h"
#include "cli/frame_range.h"
#include "compiler/plan.h"
#include "compiler/track_def.h"
#include "runtime/csg.h"
#include "runtime/image_io.h"
#include "runtime/plan_view.h"

namespace ctl::cli {
namespace {

struct PlanArgs {
  std::string file, output, frames, view = "fit", underlay = "wire";
  int width = 1024;
  int labelEvery = 0;
};

int usage(const std::string& message) {
  std::cerr << "ctl: error: " << message << "\n";
  return kUsage;
}

// The set's models as runtime models, for the wire underlay. Until the animation table
// carries the models (scene_from_table), the plan reads them from the program.
runtime::PrimitiveKind kindOf(decl::PrimitiveKind k) {
  using K = decl::PrimitiveKind;
  using R = runtime::PrimitiveKind;
  switch (k) {
    case K::Cone:
      return R::cone;
    case K::Cube:
      return R::cube;
    case K::Cylinder:
      return R::cylinder;
    case K::Ellipsoid:
      return R::ellipsoid;
    case K::Plane:
      return R::plane;
    case K::Sphere:
      return R::sphere;
    case K::Torus:
      return R::torus;
  }
  return R::sphere;
}

int addCsg(runtime::CsgTree& tree, const decl::Csg& c) {
  using Op = decl::Csg::Op;
  if (c.op == Op::Leaf || !c.left || !c.right) return runtime::csgLeaf(tree, c.primitive);
  const int l = addCsg(tree, *c.left), r = addCsg(tree, *c.right);
  const runtime::CsgOp op = c.op == Op::Union          ? runtime::CsgOp::unite
                            : c.op == Op::Intersection ? runtime::CsgOp::intersect
                                                       : runtime::CsgOp::subtract;
  return runtime::csgCombine(tree, op, l, r);
}

runtime::Model runtimeModel(const decl::Model& m, const Program& p) {
  runtime::Model out;
  out.name = m.name;
  for (const auto& dp : m.primitives) {
    runtime::Primitive rp;
    rp.name = dp.name;
    rp.kind = kindOf(dp.kind);
    rp.centre = {dp.center[0], dp.center[1], dp.center[2]};
    rp.rotation = {dp.rotation[0], dp.rotation[1], dp.rotation[2]};
    rp.scale = {dp.scale[0], dp.scale[1], dp.scale[2]};
    rp.tubeRadius = dp.minorRadius;
    out.primitives.push_back(rp);
  }
  for (const auto& part : m.parts) {
    if (!part.shape) continue;
    runtime::Solid s;
    addCsg(s.tree, *part.shape);
    s.material.name = part.material;
    if (auto it = p.materials.find(part.material); it != p.materials.end())
      s.material.colour = {it->second.color[0], it->second.color[1], it->second.color[2]};
    out.solids.push_back(std::move(s));
  }
  return out;
}

runtime::Scene setUnderlay(const decl::SetDef& set, const Program& p) {
  runtime::Scene s;
  std::map<std::string, int> index;
  for (const auto& placed : set.models) {
    auto m = p.models.find(placed.model);
    if (m == p.models.end()) continue;
    auto [it, fresh] = index.emplace(placed.model, int(s.models.size()));
    if (fresh) s.models.push_back(runtimeModel(m->second, p));
    runtime::Instance inst;
    inst.model = it->second;
    inst.transform =
        glm::translate(runtime::Mat4(1.0), runtime::Vec3(placed.at[0], placed.at[1], placed.at[2]));
    s.instances.push_back(inst);
  }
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
  if (!a.frames.empty()) {
    int f = 0, l = 0;
    if (!parseFrameRange(a.frames, f, l))
      return usage(fmt::format("--frames '{}': expected a range like 1-90", a.frames));
    if (l < f) return usage(fmt::format("--frames '{}': the range is empty", a.frames));
    first = f, last = l;
  }
  if (a.width < 64 || a.width > 8192) return usage("--width: between 64 and 8192 pixels");
  if (a.labelEvery < 0) return usage("--label-every: a frame count, 0 for none");

  std::string text;
  if (!readFile(a.file, text)) {
    std::cerr << fmt::format("ctl: error: cannot read '{}'\n", a.file);
    return kReadError;
  }
  SourceSet sources;
  Provenance prov;
  std::optional<Program> program;
  std::optional<table::Table> table;
  if (text.rfind("ctl-table ", 0) == 0) {
    int status = kOk;
    table = loadTable(a.file, common, status);
    if (!table) return status;
    std::cerr << "ctl: note: an animation table holds no tracks or models; the plan shows "
                 "frame locations and headings only (give the script for the rest)\n";
  } else {
    Diagnostics diags(diagOptions(common));
    program = checkText(a.file, std::move(text), sources, diags, {common.includes});
    if (program) table = plan(*program, diags, &prov);
    diags.print(std::cerr);
    if (!table || diags.hasErrors()) return kScriptError;
  }

  const decl::SetDef* set = nullptr;
  if (program && !program->scene.set.empty())
    if (auto it = program->sets.find(program->scene.set); it != program->sets.end())
      set = &it->second;
  std::vector<runtime::PlanTrack> tracks;
  if (program) tracks = planTracks(*program, *table);

  runtime::PlanRequest req;
  req.first = first, req.last = last;
  req.labelEvery = a.labelEvery;
  if (program) req.labelFrames = keyedFrames(prov);
  const bool parallel = set && set->parallelPlan;
  const double ground = set ? set->ground : 0.0;
  if (a.view == "set") {
    req.projection.parallel = parallel;
    req.projection.ground = ground;
    req.projection.height = set ? set->viewerHeight : 20.0;
    req.projection.size = a.width;
  } else {
    std::vector<glm::dvec2> extra;
    if (set)
      for (const auto& m : set->models) extra.push_back({m.at[0], m.at[2]});
    req.projection =
        runtime::fitPlan(*table, tracks, first, last, parallel, ground, a.width, extra);
  }
  runtime::Scene underlay;
  if (set && a.underlay == "wire") {
    underlay = setUnderlay(*set, *program);
    req.underlay = &underlay;
  }
  req.subtitle = set ? fmt::format("set {}, {} plan, viewer height {:.4g}", set->name,
                                   parallel ? "parallel" : "perspective", req.projection.height)
                     : fmt::format("no set, plan from height {:.4g}", req.projection.height);
  if (a.view == "fit") req.subtitle += " (fitted)";

  runtime::PlanLayout layout;
  const runtime::Image image = runtime::renderPlan(*table, tracks, req, &layout);
  for (const auto& w : layout.warnings) std::cerr << "ctl: warning: " << w << "\n";
  if (auto r = runtime::writeImage(a.output, image); !r) {
    std::cerr << fmt::format("ctl: error: cannot write '{}': {}\n", a.output, r.error);
    return kWriteError;
  }
  return kOk;
}

}  // namespace

Command addPlanCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "plan", "Draw the plan view: the set from above with tracks, frame locations and headings");
  auto a = std::make_shared<PlanArgs>();
  sub->add_option("FILE", a->file, "A script (or an animation table: frame locations only)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--frames", a->frames, "Frame range A-B (default: the whole scene)");
  sub->add_option("--width", a->width, "Width (and height) of the plan square in pixels")
      ->default_str("1024");
  sub->add_option("--view", a->view,
                  "fit: take in every track and frame location; set: the set's own field "
                  "(its viewer height over the origin, §2.4.1)")
      ->check(CLI::IsMember({"fit", "set"}))
      ->default_str("fit");
  sub->add_option("--label-every", a->labelEvery,
                  "Also number every n-th frame (keyed frames are always numbered)");
  sub->add_option("--underlay", a->underlay, "The set's models under the tracks: wire or none")
      ->check(CLI::IsMember({"wire", "none"}))
      ->default_str("wire");
  sub->add_option("-o,--output", a->output, "Image to write (.png, .tif, .jpg, .exr)")->required();
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
