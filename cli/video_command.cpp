// ctl video PATTERN [--frames A-B] [--fps N] [--reverse] [--loop] [--each N]
//           [--hold F=N …] -o anim.gif|anim.mp4: playback of a rendered sequence
// (SPEC §9, thesis §4.6); timing rules in runtime/output/video.h.
#include <fmt/format.h>

#include <cctype>
#include <iostream>

#include "base/integer.h"
#include "cli/command.h"
#include "runtime/image/frame_pattern.h"
#include "runtime/image/image_io.h"
#include "runtime/output/video.h"

namespace ctl::cli {
namespace {

struct VideoArgs {
  std::string pattern, output, frames;
  double fps = 25;
  bool reverse = false, loop = false, twos = false;
  int each = 1;
  std::vector<std::string> holds;
};

constexpr size_t kMaxSlots = 20000;

bool endsWith(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  for (size_t i = 0; i < tail.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - tail.size() + i])) != tail[i])
      return false;
  return true;
}

int run(const VideoArgs& a, const Common& common) {
  const bool gif = endsWith(a.output, ".gif"), mp4 = endsWith(a.output, ".mp4");
  if (!gif && !mp4) return usage(common, fmt::format("-o '{}': write a .gif or an .mp4", a.output));
  if (!runtime::hasFrameField(a.pattern))
    return usage(common, fmt::format("'{}' has no frame number field: write {}", a.pattern,
                                     runtime::kFrameFieldForms));
  if (!(a.fps > 0 && a.fps <= 100)) return usage(common, "--fps: more than 0, at most 100");
  if (a.each < 1 || a.each > 100) return usage(common, "--each: 1 to 100");
  if (mp4 && a.loop)
    report(common, "note") << "an MP4 has no loop flag; --loop only changes GIFs\n";
  runtime::PlaybackSettings ps;
  ps.fps = a.fps;
  ps.reverse = a.reverse;
  ps.loop = a.loop;
  ps.each = a.twos ? 2 : a.each;
  for (const auto& h : a.holds) {
    const size_t eq = h.find('=');
    int frame = 0, count = 0;
    if (eq == std::string::npos || !base::parseInt(h.substr(0, eq), frame) ||
        !base::parseInt(h.substr(eq + 1), count) || count < 0 || count > 10000)
      return usage(common, fmt::format("--hold '{}': expected FRAME=COUNT, like 12=25", h));
    ps.holds[frame] = count;
  }
  std::vector<int> present = runtime::existingFrames(a.pattern);
  if (present.empty()) {
    report(common, "error") << fmt::format("no files match '{}'\n", a.pattern);
    return kReadError;
  }
  int first = present.front(), last = present.back();
  if (!a.frames.empty()) {
    std::vector<int> listed;
    if (int rc = framesOption(common, a.frames, listed); rc != kOk) return rc;
    first = listed.front(), last = listed.back();
    // Frames the list skips hold the one before (a list with steps plays on twos, threes…).
    std::vector<int> inRange;
    for (int f : present)
      if (std::binary_search(listed.begin(), listed.end(), f)) inRange.push_back(f);
    // A frame before the range may still be showing at its start (a hold).
    for (auto it = present.rbegin(); it != present.rend(); ++it)
      if (*it < first) {
        inRange.insert(inRange.begin(), *it);
        break;
      }
    present = inRange;
    if (present.empty()) {
      report(common, "error") << fmt::format("no files for frames {}-{} match '{}'\n", first, last,
                                             a.pattern);
      return kReadError;
    }
  }
  const std::vector<int> slots = runtime::playbackOrder(first, last, present, ps);
  if (slots.empty()) return usage(common, "nothing to play: every frame is held for 0 slots");
  if (slots.size() > kMaxSlots)
    return usage(common, fmt::format("{} pictures is too long a playback (at most {})",
                                     slots.size(), kMaxSlots));
  std::map<int, runtime::Image> images;
  for (int f : slots) {
    if (images.count(f)) continue;
    const std::string path = runtime::framePath(a.pattern, f);
    std::string error;
    auto im = runtime::readImage(path, &error);
    if (!im) {
      report(common, "error") << fmt::format("cannot read '{}': {}\n", path, error);
      return kReadError;
    }
    images.emplace(f, std::move(*im));
  }
  std::vector<const runtime::Image*> pictures;
  for (int f : slots) pictures.push_back(&images.at(f));
  makeParentFolder(a.output);
  const runtime::VideoResult r = gif ? runtime::writeGif(a.output, pictures, a.fps, a.loop)
                                     : runtime::writeMp4(a.output, pictures, a.fps);
  for (const auto& n : r.notes) report(common, "note") << n << "\n";
  if (!r) {
    report(common, "error") << r.error << "\n";
    return kWriteError;
  }
  // §4.6: "the time taken for the completion of each cycle is given to the animator".
  std::cerr << fmt::format("{}: {} pictures of {} frames ({}-{}), {:.2f} s at {:g} fps{}\n",
                           a.output, slots.size(), images.size(), first, last, slots.size() / a.fps,
                           a.fps, mp4 ? "" : (a.loop ? ", looping" : ", playing once"));
  return kOk;
}

}  // namespace

Command addVideoCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("video",
                                 "Play back rendered frames as an animated GIF or an MP4 (ffmpeg)");
  auto a = std::make_shared<VideoArgs>();
  sub->add_option("PATTERN", a->pattern, "The frames' files, like out/frame.####.png")->required();
  sub->add_option(
      "--frames", a->frames,
      "Frames: 1-90, 1-90x2 (plays on twos) or a list (default: first to last file found)");
  sub->add_option("--fps", a->fps, "Pictures per second")->default_str("25");
  sub->add_flag("--reverse", a->reverse, "Play backwards");
  sub->add_flag("--loop", a->loop, "GIF: play forever (default: once)");
  sub->add_option("--each", a->each, "Show every frame this many times")->default_str("1");
  sub->add_flag("--twos", a->twos, "Double framing: every frame twice (--each 2)");
  sub->add_option("--hold", a->holds, "FRAME=COUNT: show that frame COUNT times in all")
      ->delimiter(',');
  sub->add_option("-o,--output", a->output, "anim.gif or anim.mp4")->required();
  sub->footer(
      "Examples:\n  ctl video \"out/frame.####.png\" --loop -o out/anim.gif\n  ctl video "
      "\"out/frame.####.png\" --fps 25 -o out/anim.mp4");
  addVerbosityFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
