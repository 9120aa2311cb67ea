// Frame lists: the one syntax for naming frames, on every command's --frames and in the
// table's frame ranges. Items separated by commas, each
//   N          one frame
//   A-B, A..B  the frames A to B (A..B is what scripts write; negative frames: -5..-1, -5--1)
//   …xS        every S-th frame from A up to B: 1-420x2
// so "1-420x2,500" is frames 1, 3, …, 419 and 500.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ctl::table {

// At most this many frames in one list (a day of film at 1,000 fps is 86.4 million).
inline constexpr size_t kMaxListedFrames = 10'000'000;

// The frames in ascending order, each once; nullopt and `error` (naming the item and what
// to write instead) when the text is malformed or holds more than kMaxListedFrames.
std::optional<std::vector<int>> parseFrameList(std::string_view spec, std::string& error);

}  // namespace ctl::table
