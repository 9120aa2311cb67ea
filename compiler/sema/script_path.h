// A file named in a script (a texture, a model description file) is relative to
// the folder of the script that names it; the forms only read the name.
#pragma once

#include <string>

namespace ctl {

// `name` as a path from the current folder: unchanged when absolute, else joined
// to `scriptFolder` (the naming script's folder) and normalised.
std::string scriptPath(const std::string& scriptFolder, const std::string& name);

}  // namespace ctl
