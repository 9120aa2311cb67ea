// libFuzzer target over the output-pattern parser (runtime/image/frame_pattern: `-o`, a
// script's render output, the storyboard's and video's inputs). The first four bytes are a
// frame number, the rest the pattern. Traps when a pattern without a field is not kept as
// it is, or when two frames would be written to one file. Run by tests/fuzz/smoke.sh.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "runtime/image/frame_pattern.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  int frame = 0;
  std::memcpy(&frame, data, 4);
  if (frame == INT32_MAX) --frame;
  const std::string_view pattern(reinterpret_cast<const char*>(data) + 4, size - 4);
  const std::string a = ctl::runtime::framePath(pattern, frame);
  const std::string b = ctl::runtime::framePath(pattern, frame + 1);
  if (!ctl::runtime::hasFrameField(pattern)) {
    if (a != pattern || b != pattern) __builtin_trap();
  } else if (a == b) {
    __builtin_trap();
  }
  return 0;
}
