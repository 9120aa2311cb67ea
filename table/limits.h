// Limits a script, a table and the command line share, so that what one accepts the others
// accept too (docs/language.md `scene`, `render`; docs/render.md; docs/table-format.md
// "What a reader checks"). The compiler's forms and the table reader both use these.
#pragma once

namespace ctl::table {

inline constexpr int kMinWidth = 8;                   // image width in pixels: the scene's `width`,
inline constexpr int kMaxWidth = 16384;               // every command's --width
inline constexpr int kMaxSamples = 1024;              // samples per pixel: `samples`, --samples
inline constexpr int kMinDepth = 1;                   // ray depth (bounces after the primary ray):
inline constexpr int kMaxDepth = 64;                  // `max_depth`
inline constexpr int kMaxFrame = 10000000;            // frame numbers: `start`, `end`, 0 up
inline constexpr int kMaxSceneNumber = 1000000;       // the scene's `number`, 0 up
inline constexpr double kMinFps = 1, kMaxFps = 1000;  // frames per second: `fps`
inline constexpr int kMaxFieldPart = 1000;            // each side of the field ratio, 1 up (§4.5)
inline constexpr int kMaxSceneFrames = 200000;        // frames of one scene, last - first + 1:
                                                      // 2 h 19 min at 24 fps; planning costs
                                                      // ~10 KB a frame for 4 objects
inline constexpr int kMaxCsgLeaves = 4096;            // primitives named in one display's CSG tree:
                                                      // a script's or model file's expression terms
// Operators on the way down a display's shape: any tree within the leaf limit (a chain
// `a + b + c + …` is one deeper per term). The runtime walks trees with a stack of its
// own (runtime/trace/csg.cpp), so depth costs no C++ stack there.
inline constexpr int kMaxCsgDepth = kMaxCsgLeaves - 1;

}  // namespace ctl::table
