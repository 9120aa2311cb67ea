#include "runtime/output/runtime.h"
namespace ctl::runtime {
// Part of every frame's content hash: a renderer change re-renders every frame.
const char* rendererVersion() {
  return "ctl-runtime-1";
}
}  // namespace ctl::runtime
