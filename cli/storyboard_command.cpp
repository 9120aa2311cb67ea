// ctl storyboard PATTERN [--frames A-B] [--columns N] [--tile-width W] -o sheet.png: a
// contact sheet of rendered frames with their numbers (SPEC §9, thesis §4.6, Fig 4.11).
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "runtime/image/contact_sheet.h"
#include "runtime/image/frame_pattern.h"
#include "runtime/image/image_io.h"

namespace ctl::cli {
namespace {

struct StoryboardArgs {
  std::string pattern, output, frames, title;
  int columns = 5;
  int tileWidth = 0;
};

constexpr size_t kMaxFrames = 2000;

int run(const StoryboardArgs& a, const Common& common) {
  if (!runtime::hasFrameField(a.pattern))
    return usage(common, fmt::format("'{}' has no frame number field: write {}", a.pattern,
                                     runtime::kFrameFieldForms));
  if (a.columns < 1) return usage(common, "--columns: at least 1");
  if (a.tileWidth < 0 || a.tileWidth > 4096) return usage(common, "--tile-width: 1 to 4096 pixels");
  std::vector<int> frames;
  if (!a.frames.empty()) {
    if (int rc = framesOption(common, a.frames, frames); rc != kOk) return rc;
    if (frames.size() > kMaxFrames)
      return usage(common, fmt::format("--frames '{}': at most {} frames on one sheet", a.frames,
                                       kMaxFrames));
  } else {
    frames = runtime::existingFrames(a.pattern);
    if (frames.empty()) {
      report(common, "error") << fmt::format("no files match '{}'\n", a.pattern);
      return kReadError;
    }
    if (frames.size() > kMaxFrames)
      return usage(common, fmt::format("{} frames match '{}': choose at most {} with --frames",
                                       frames.size(), a.pattern, kMaxFrames));
  }
  std::vector<runtime::SheetFrame> sheet;
  int missing = 0;
  for (int f : frames) {
    runtime::SheetFrame s;
    s.frame = f;
    const std::string path = runtime::framePath(a.pattern, f);
    std::string error;
    s.image = runtime::readImage(path, &error);
    if (!s.image) {
      ++missing;
      report(common, "warning") << fmt::format("frame {}: cannot read '{}'{}\n", f, path,
                                               error.empty() ? "" : ": " + error);
    }
    sheet.push_back(std::move(s));
  }
  if (missing == int(frames.size())) {
    report(common, "error") << fmt::format("none of the {} frames could be read\n", frames.size());
    return kReadError;
  }
  runtime::SheetSettings settings;
  settings.columns = a.columns;
  settings.tileWidth = a.tileWidth;
  settings.title = a.title.empty()
                       ? fmt::format("{}  frames {}-{}", a.pattern, frames.front(), frames.back())
                       : a.title;
  const runtime::Image image = runtime::contactSheet(sheet, settings);
  return writeOutputImage(common, a.output, image);
}

}  // namespace

Command addStoryboardCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("storyboard",
                                 "A contact sheet of rendered frames, each with its frame number");
  auto a = std::make_shared<StoryboardArgs>();
  sub->add_option("PATTERN", a->pattern, "The frames' files, like out/frame.####.png")->required();
  sub->add_option("--frames", a->frames,
                  "Frames: 1-90, 1-90x2 or a list like 1-10,20 (default: every file that matches); "
                  "missing frames show "
                  "as crossed-out tiles");
  sub->add_option("--columns", a->columns, "Frames per row")->default_str("5");
  sub->add_option("--tile-width", a->tileWidth,
                  "Width of each frame on the sheet (default: the frames' own)");
  sub->add_option("--title", a->title, "A line above the frames (default: the pattern and range)");
  sub->add_option("-o,--output", a->output, "Image to write (.png, .tif, .jpg, .exr)")->required();
  sub->footer(
      "Examples:\n  ctl storyboard \"out/frame.####.png\" -o out/storyboard.png\n  ctl storyboard "
      "\"out/frame.####.png\" --frames 1-120x12 --columns 5 -o out/sheet.png");
  addVerbosityFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
