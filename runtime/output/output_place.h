// Where a render's frames go when the script names them (`render { output "…" }`): a script
// from someone else's repository must not write (nor make folders, nor clear temporaries)
// outside its own folder. The output folder a user gives with -o is theirs to choose and is
// not checked here.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ctl::runtime {

// `pattern` as the script at `input` ("-": standard input, the current folder) means it:
// a relative pattern is relative to the script's folder (`x.ctl` gives it unchanged,
// `shots/x.ctl` prefixes `shots/`). Unless `allowOutside`, the result must stay inside the
// script's folder, after `..` and symlinks of the folders that exist; otherwise nullopt
// and `error` says where it would have written.
std::optional<std::string> scriptOutputPattern(const std::filesystem::path& input,
                                               const std::string& pattern, bool allowOutside,
                                               std::string& error);

}  // namespace ctl::runtime
