// ctl export FILE|TABLE [--format gltf|glb|usda|pov] [--frames A-B] -o OUT: the scene in
// the files another program reads (docs/export.md). A script is compiled first; the export
// itself starts from the table (runtime/export). What a format cannot carry is a warning
// naming the object and property; --Werror makes it an error.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "runtime/export/export.h"

namespace ctl::cli {
namespace {

struct ExportArgs {
  std::string file, format, frames, output;
};

int run(const ExportArgs& a, const Common& common) {
  std::optional<runtime::ExportFormat> format = a.format.empty()
                                                    ? runtime::exportFormatOfPath(a.output)
                                                    : runtime::exportFormatNamed(a.format);
  if (!format)
    return usage(
        common,
        a.format.empty()
            ? fmt::format("output '{}': the extension names no format; give --format "
                          "gltf, glb, usda or pov",
                          a.output)
            : fmt::format("--format: unknown format '{}' (gltf, glb, usda or pov)", a.format));
  int status = kOk;
  auto t = loadTable(a.file, common, status);
  if (!t) return status;
  int first = t->firstFrame, last = t->lastFrame;
  if (!a.frames.empty()) {
    std::vector<int> frames;
    if (int rc = framesOption(common, a.frames, frames); rc != kOk) return rc;
    // The formats carry one timeline of keys, so the frames are one run A-B.
    if (!contiguous(frames))
      return usage(common,
                   fmt::format("--frames '{}': export takes one run of frames A-B, not a list "
                               "with steps or gaps",
                               a.frames));
    first = frames.front(), last = frames.back();
    if (first < t->firstFrame || last > t->lastFrame)
      return usage(common, fmt::format("--frames: {}-{} is outside the scene (frames {}..{})",
                                       first, last, t->firstFrame, t->lastFrame));
  }
  std::vector<runtime::ExportFile> files;
  std::vector<runtime::ExportWarning> warnings;
  try {
    const runtime::ExportScene scene = runtime::exportSceneOf(*t, first, last);
    warnings = scene.warnings;
    files = runtime::exportFiles(scene, *format, a.output, warnings);
  } catch (const std::exception& e) {
    report(common, "error") << fmt::format("{}: {}\n", inputName(a.file), e.what());
    return kScriptError;
  }
  for (const auto& w : warnings)
    if (common.werror || !common.quiet)
      report(common, common.werror ? "error" : "warning")
          << fmt::format("{}: {}: {}\n", w.object, w.property, w.message);
  if (common.werror && !warnings.empty()) return kScriptError;
  for (const auto& f : files)
    if (int rc = writeOutput(common, f.path, f.bytes); rc != kOk) return rc;
  return kOk;
}

}  // namespace

Command addExportCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "export", "Write the scene for another program: glTF, USD or POV-Ray (docs/export.md)");
  auto a = std::make_shared<ExportArgs>();
  sub->add_option("FILE", a->file, "The script or animation table")->required();
  sub->add_option("--format", a->format,
                  "gltf, glb, usda or pov (default: the output's extension)");
  sub->add_option("--frames", a->frames, "The frames A-B (default: the whole scene)");
  sub->add_option("-o,--output", a->output, "The file to write (.gltf, .glb, .usda, .pov)")
      ->required();
  addCommonFlags(sub, common);
  sub->footer(
      "Examples:\n  ctl export examples/procession.ctl -o out/procession.glb\n"
      "  ctl export out/procession.table --format usda -o out/procession.usda\n"
      "  ctl export examples/procession.ctl --frames 1-48 -o out/procession.pov");
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
