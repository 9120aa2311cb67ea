// ctl plot FILE|TABLE --object NAME[,NAME…] [--param P] [--frames A-B] -o plot.svg:
// motion graphs (SPEC §9), a parameter of several objects against time, as SVG.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "compiler/syntax/spelling.h"
#include "runtime/wire/plot.h"

namespace ctl::cli {
namespace {

struct PlotArgs {
  std::string file, output, param = "distance", frames;
  std::vector<std::string> objects;
};

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

int run(const PlotArgs& a, const Common& common) {
  runtime::PlotRequest req;
  auto param = runtime::plotParamFromName(a.param);
  if (!param) {
    std::string hint = closestMatch(a.param, runtime::plotParamNames());
    return usage(common, fmt::format("unknown parameter '{}'{}; one of: {}", a.param,
                                     hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                                     joined(runtime::plotParamNames())));
  }
  req.param = *param;
  if (!a.frames.empty()) {
    std::vector<int> frames;
    if (int rc = framesOption(common, a.frames, frames); rc != kOk) return rc;
    req.first = frames.front();
    req.last = frames.back();
    if (!contiguous(frames)) req.frames = std::move(frames);
  }
  for (const auto& o : a.objects)
    if (!o.empty()) req.objects.push_back(o);
  if (req.objects.empty()) return usage(common, "--object: name at least one object");

  int status = kOk;
  auto t = loadTable(a.file, common, status);
  if (!t) return status;

  runtime::PlotError err;
  auto plot = runtime::layoutPlot(*t, req, err);
  if (!plot) {
    if (err.code == runtime::PlotError::Code::UnknownObject) {
      std::vector<std::string> names;
      for (const auto& o : t->objects) names.push_back(o.name);
      std::string hint = closestMatch(err.subject, names);
      return usage(common,
                   fmt::format("{} in '{}'{}; objects: {}", err.message, a.file,
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                               joined(names)));
    }
    return usage(common, err.message);
  }
  for (const auto& w : plot->warnings) report(common, "warning") << w << "\n";
  const std::string svg = runtime::renderSvg(*plot);

  return writeOutput(common, a.output, svg);
}

}  // namespace

Command addPlotCommand(CLI::App& app, Common& common) {
  auto* sub =
      app.add_subcommand("plot", "Draw motion graphs: a parameter of objects against time, as SVG");
  auto a = std::make_shared<PlotArgs>();
  sub->add_option("FILE", a->file, "A script or an animation table")->required();
  sub->add_option("--object", a->objects, "Objects to plot: NAME[,NAME…] (or repeat the flag)")
      ->required()
      ->delimiter(',');
  sub->add_option("--param", a->param, "What to plot: " + joined(runtime::plotParamNames()))
      ->default_str("distance");
  sub->add_option("--frames", a->frames,
                  "Frames: 1-90, 1..90, 1-90x2 or a list like 1-10,20 (default: the whole scene)");
  sub->add_option("-o,--output", a->output, "SVG file to write; - for standard output")->required();
  sub->footer(
      "Examples:\n  ctl plot examples/procession.ctl --object chief --param speed -o speed.svg\n  "
      "ctl plot examples/procession.ctl --object chief,blue --frames 1-60 -o distance.svg");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
