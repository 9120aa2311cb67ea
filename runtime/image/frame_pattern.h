// File names under a frame-number pattern, as `ctl render` writes them and the
// storyboard and video read them: in "out/frame.####.png" the last run of '#' is the
// frame number, zero-padded to the run's length (a longer number is written whole; a
// negative frame keeps its sign: -001). A printf field, "out/frame.%04d.png" (or "%d", no
// padding), is the same as "####" (ffmpeg's and Blender's way); the later of the two counts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ctl::runtime {

bool hasFrameField(std::string_view pattern);
// What a pattern without a field is told to write.
inline constexpr const char* kFrameFieldForms =
    "#### or %04d for the frame number, like out/frame.####.png";
std::string framePath(std::string_view pattern, int frame);
// The frames whose files exist under the pattern, ascending (each name must be exactly
// what framePath gives for its frame).
std::vector<int> existingFrames(const std::string& pattern);

}  // namespace ctl::runtime
