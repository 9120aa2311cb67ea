#include "base/allocator.h"

#ifdef CTL_MIMALLOC
#include <mimalloc.h>
#endif

namespace ctl::base {

void tuneAllocator() {
#ifdef CTL_MIMALLOC
  // 2 MiB pages (transparent huge pages, which the kernel gives on madvise), committed at
  // once: a 10 MB script's check touches 400 MB in small blocks, and with 4 KiB pages a
  // third of its time went to page faults and TLB misses (bench/bench_check: 4.5 → 2.9
  // CPU-seconds). Defaults only: MIMALLOC_* environment variables still win.
  mi_option_set_enabled_default(mi_option_large_os_pages, true);
  mi_option_set_default(mi_option_eager_commit_delay, 0);
#endif
}

}  // namespace ctl::base
