// Limits a script, a table and the command line share, so that what one accepts the others
// accept too (docs/language.md `width`, `samples`; docs/render.md).
#pragma once

namespace ctl::table {

inline constexpr int kMinWidth = 8;       // image width in pixels: the scene's `width`,
inline constexpr int kMaxWidth = 16384;   // every command's --width
inline constexpr int kMaxSamples = 1024;  // samples per pixel: `samples`, --samples
inline constexpr int kMaxSceneFrames = 200000;  // frames of one scene, last - first + 1:
                                                // 2 h 19 min at 24 fps; planning costs
                                                // ~10 KB a frame for 4 objects
inline constexpr int kMaxCsgLeaves = 4096;  // primitives named in one display's CSG tree:
                                            // a script's or model file's expression terms

}  // namespace ctl::table
