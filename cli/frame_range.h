// Integers as typed on the command line (frame lists are table/frame_list.h).
#pragma once

#include <string>
#include <string_view>

namespace ctl::cli {

bool parseInt(std::string_view s, int& out);

}  // namespace ctl::cli
