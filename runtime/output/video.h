// Playback of a rendered sequence (SPEC §9, thesis §4.6 "video"): the frames at a rate,
// forward or in reverse, with holds and double framing, as an animated GIF (written with
// OpenImageIO) or an MP4 movie (through ffmpeg, when it is installed).
//
// Timing is by slots: a movie at `fps` shows one picture per slot. Every frame number in
// the range gets `each` slots (each = 2 is double framing, "on twos", §5.4.4), or the
// count its hold gives it. A frame with no picture — a sequence computed only on
// alternate frames, a pencil test of every n-th frame (§4.3.2) — shows the picture
// before it, so the sequence still plays in time.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/image/image.h"

namespace ctl::runtime {

struct PlaybackSettings {
  double fps = 25;
  bool reverse = false;
  bool loop = false;         // GIF: play forever; otherwise once
  int each = 1;              // slots per frame; 2 = double framing
  std::map<int, int> holds;  // frame -> its slots in all (a hold), instead of `each`
};

// The frame whose picture fills each slot, in playing order. `present` lists the frames
// that have pictures; slots before the first present frame show that first one. Empty
// when nothing is present or the range is empty.
std::vector<int> playbackOrder(int first, int last, const std::vector<int>& present,
                               const PlaybackSettings& settings);

struct VideoResult {
  bool ok = true;
  std::string error;
  std::vector<std::string> notes;  // e.g. the GIF delay rounding
  explicit operator bool() const { return ok; }
};

// An animated GIF, one subimage per slot, written atomically. GIF delays are whole
// hundredths of a second: the delay is 100 / fps rounded down, as OpenImageIO writes it
// (a note says when that changes the rate). OpenImageIO 2.4 always marks a GIF to loop
// forever; without `loop` that marker (the NETSCAPE2.0 block) is taken out, so the GIF
// plays once.
VideoResult writeGif(const std::string& path, const std::vector<const Image*>& slots, double fps,
                     bool loop);

// An H.264 MP4 through `ffmpeg` (a program name looked up on PATH, or a path), fed raw
// 8-bit sRGB frames on a pipe; odd sizes are padded to even. Fails with a clear message
// when ffmpeg cannot be found.
VideoResult writeMp4(const std::string& path, const std::vector<const Image*>& slots, double fps,
                     const std::string& ffmpeg = "ffmpeg");

// The full path of a program on PATH (or the name itself when it holds a '/' and exists).
// Only absolute PATH entries are searched: an empty or relative entry (the current folder,
// to a shell) is ignored.
std::optional<std::string> findProgram(const std::string& name);

}  // namespace ctl::runtime
