// The allocator's settings, made first thing in main() by the programs that parse large
// scripts (ctl, bench_check). The programs are linked with mimalloc (CMakeLists.txt,
// ctl_allocator); under the sanitizers, which bring their own malloc, this does nothing.
#pragma once

namespace ctl::base {

void tuneAllocator();

}  // namespace ctl::base
