// libFuzzer target over the table reader: bytes -> table::read (-> write -> read).
// Besides crashes, hangs and sanitizer reports, it traps when an error names no line of
// the text, or when a table it accepts does not survive a write and a read unchanged
// (write(read(t)) is the table, byte for byte: docs/table-format.md). Run by
// tests/fuzz/smoke.sh.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "table/table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  ctl::table::ReadError err;
  auto t = ctl::table::read(text, err);
  if (!t) {
    const long lines = long(std::count(text.begin(), text.end(), '\n')) + 1;
    if (err.line < 0 || err.line > lines || err.message.empty()) __builtin_trap();
    return 0;
  }
  const std::string once = ctl::table::write(*t);
  ctl::table::ReadError again;
  auto back = ctl::table::read(once, again);
  if (!back || !(*back == *t) || ctl::table::write(*back) != once) __builtin_trap();
  return 0;
}
