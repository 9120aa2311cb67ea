// ctl export FILE|TABLE [--format gltf|glb|usda|pov] [--frames A-B] -o OUT: the scene in
// the files another program reads (docs/export.md). A script is compiled first; the export
// itself starts from the table (runtime/export). What a format cannot carry is a warning
// naming the object and property; --Werror makes it an error.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/frame_range.h"
#include "runtime/export/export.h"

namespace ctl::cli {
namespace {

struct ExportArgs {
  std::string file, format, frames, output;
};

int run(const ExportArgs& a, const Common& common) {
  std::optional<runtime::ExportFormat> format =
      a.format.empty() ? runtime::exportFormatOfPath(a.output) : runtime::exportFormatNamed(a.format);
  if (!format)
    return usage(a.format.empty()
                     ? fmt::format("output '{}': the extension names no format; give --format "
                                   "gltf, glb, usda or pov",
                                   a.output)
                     : fmt::format("--format: unknown format '{}' (gltf, glb, usda or pov)", a.format));
  int status = kOk;
  auto t = loadTable(a.file, common, status);
  if (!t) return status;
  int first = t->firstFrame, last = t->lastFrame;
  if (!a.frames.empty()) {
    if (!parseFrameRange(a.frames, first, last) || first > last)
      return usage(fmt::format("--frames: '{}' is not a range A-B", a.frames));
    if (first < t->firstFrame || last > t->lastFrame)
      return usage(fmt::format("--frames: {}-{} is outside the scene (frames {}..{})", first, last,
                               t->firstFrame, t->lastFrame));
  }
  std::vector<runtime::ExportFile> files;
  std::vector<runtime::ExportWarning> warnings;
  try {
    const runtime::ExportScene scene = runtime::exportSceneOf(*t, first, last);
    warnings = scene.warnings;
    files = runtime::exportFiles(scene, *format, a.output, warnings);
  } catch (const std::exception& e) {
    std::cerr << fmt::format("ctl: error: {}: {}\n", a.file, e.what());
    return kScriptError;
  }
  for (const auto& w : warnings)
    std::cerr << fmt::format("{}: {}: {}: {}\n", common.werror ? "ctl: error" : "ctl: warning",
                             w.object, w.property, w.message);
  if (common.werror && !warnings.empty()) return kScriptError;
  for (const auto& f : files) {
    makeParentFolder(f.path);
    if (!writeFileAtomic(f.path, f.bytes)) {
      std::cerr << fmt::format("ctl: error: cannot write '{}'\n", f.path);
      return kWriteError;
    }
  }
  return kOk;
}

}  // namespace

Command addExportCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "export", "Write the scene for another program: glTF, USD or POV-Ray (docs/export.md)");
  auto a = std::make_shared<ExportArgs>();
  sub->add_option("FILE", a->file, "The script or animation table")->required();
  sub->add_option("--format", a->format, "gltf, glb, usda or pov (default: the output's extension)");
  sub->add_option("--frames", a->frames, "The frames A-B (default: the whole scene)");
  sub->add_option("-o,--output", a->output, "The file to write (.gltf, .glb, .usda, .pov)")
      ->required();
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
