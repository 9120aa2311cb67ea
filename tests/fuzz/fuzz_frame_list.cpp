// libFuzzer target over the frame-list parser (table/frame_list: every --frames and the
// table's frame ranges). Traps unless a parse gives frames ascending, each once, at most
// kMaxListedFrames of them, or an error that says something. Run by tests/fuzz/smoke.sh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "table/frame_list.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view spec(reinterpret_cast<const char*>(data), size);
  // Numbers of up to 5 digits: a list of millions of frames is valid and takes ~30 s
  // instrumented, which libFuzzer reports as a hang. The refusal past kMaxListedFrames is
  // table/frame_list_test's (HugeListsAreRefusedBeforeAnythingIsAllocated).
  size_t digits = 0;
  for (const char c : spec) {
    digits = c >= '0' && c <= '9' ? digits + 1 : 0;
    if (digits > 5) return 0;
  }
  std::string error;
  const auto frames = ctl::table::parseFrameList(spec, error);
  if (!frames) {
    if (error.empty()) __builtin_trap();
    return 0;
  }
  if (frames->size() > ctl::table::kMaxListedFrames) __builtin_trap();
  for (size_t i = 1; i < frames->size(); ++i)
    if ((*frames)[i - 1] >= (*frames)[i]) __builtin_trap();
  return 0;
}
