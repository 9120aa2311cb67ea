// ctl storyboard PATTERN [--frames A-B] [--columns N] [--tile-width W] -o sheet.png: a
// contact sheet of rendered frames with their numbers (SPEC §9, thesis §4.6, Fig 4.11).
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "cli/frame_range.h"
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

int run(const StoryboardArgs& a) {
  if (!runtime::hasFrameField(a.pattern))
    return usage(
        fmt::format("'{}' has no frame number field: write it like out/frame.####.png", a.pattern));
  if (a.columns < 1) return usage("--columns: at least 1");
  if (a.tileWidth < 0 || a.tileWidth > 4096) return usage("--tile-width: 1 to 4096 pixels");
  std::vector<int> frames;
  if (!a.frames.empty()) {
    int first = 0, last = 0;
    if (!parseFrameRange(a.frames, first, last) || last < first)
      return usage(fmt::format("--frames '{}': expected a range like 1-20", a.frames));
    if (size_t(last - first) >= kMaxFrames)
      return usage(
          fmt::format("--frames '{}': at most {} frames on one sheet", a.frames, kMaxFrames));
    for (int f = first; f <= last; ++f) frames.push_back(f);
  } else {
    frames = runtime::existingFrames(a.pattern);
    if (frames.empty()) {
      std::cerr << fmt::format("ctl: error: no files match '{}'\n", a.pattern);
      return kReadError;
    }
    if (frames.size() > kMaxFrames)
      return usage(fmt::format("{} frames match '{}': choose at most {} with --frames",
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
      std::cerr << fmt::format("ctl: warning: frame {}: cannot read '{}'{}\n", f, path,
                               error.empty() ? "" : ": " + error);
    }
    sheet.push_back(std::move(s));
  }
  if (missing == int(frames.size())) {
    std::cerr << fmt::format("ctl: error: none of the {} frames could be read\n", frames.size());
    return kReadError;
  }
  runtime::SheetSettings settings;
  settings.columns = a.columns;
  settings.tileWidth = a.tileWidth;
  settings.title = a.title.empty()
                       ? fmt::format("{}  frames {}-{}", a.pattern, frames.front(), frames.back())
                       : a.title;
  const runtime::Image image = runtime::contactSheet(sheet, settings);
  return writeOutputImage(a.output, image);
}

}  // namespace

Command addStoryboardCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("storyboard",
                                 "A contact sheet of rendered frames, each with its frame number");
  auto a = std::make_shared<StoryboardArgs>();
  sub->add_option("PATTERN", a->pattern, "The frames' files, like out/frame.####.png")->required();
  sub->add_option("--frames", a->frames,
                  "Frame range A-B (default: every file that matches); missing frames show "
                  "as crossed-out tiles");
  sub->add_option("--columns", a->columns, "Frames per row")->default_str("5");
  sub->add_option("--tile-width", a->tileWidth,
                  "Width of each frame on the sheet (default: the frames' own)");
  sub->add_option("--title", a->title, "A line above the frames (default: the pattern and range)");
  sub->add_option("-o,--output", a->output, "Image to write (.png, .tif, .jpg, .exr)")->required();
  (void)common;
  return {sub, [a] { return run(*a); }};
}

}  // namespace ctl::cli
