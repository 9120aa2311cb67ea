// Whole-text integer parsing for every reader of numbers typed by a person or written in a
// file (frame lists, shards, the table's fields, --hold F=N): the text must be the number
// and nothing else, and must fit in an int.
#pragma once

#include <string_view>

namespace ctl::base {

// An optional '-' then decimal digits, the whole of `s`, in int's range (INT_MIN too).
// False (and `out` untouched) for "", "+1", " 1", "1x", "2147483648".
bool parseInt(std::string_view s, int& out);

// Decimal digits only (no sign), the whole of `s`, at most INT_MAX.
bool parseUnsignedInt(std::string_view s, int& out);

}  // namespace ctl::base
