// Limits a script, a table and the command line share, so that what one accepts the others
// accept too (docs/language.md `width`, `samples`; docs/render.md).
#pragma once

namespace ctl::table {

inline constexpr int kMinWidth = 8;       // image width in pixels: the scene's `width`,
inline constexpr int kMaxWidth = 16384;   // every command's --width
inline constexpr int kMaxSamples = 1024;  // samples per pixel: `samples`, --samples
inline constexpr double kMinFps = 1;      // frames per second: the scene's `fps`
inline constexpr double kMaxFps = 1000;

}  // namespace ctl::table
