// Frame ranges as typed on the command line ("1-90", "1..90", negative frames allowed),
// shared by the commands that take --frames.
#pragma once

#include <string>
#include <string_view>

#include "base/integer.h"

namespace ctl::cli {

using base::parseInt;

// "A-B" or "A..B"; A and B may be negative ("-5--1"). False on anything else.
bool parseFrameRange(const std::string& s, int& first, int& last);

}  // namespace ctl::cli
