// Reading a whole input file (a script, an import, a model file, a table, a texture) after
// checking what it is: a directory, a device such as /dev/zero, a FIFO or a socket would
// hang the reader, read without bound or read as empty, so only a regular file is read.
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

namespace ctl::base {

// What a path names, for messages: "a directory", "a character device", "a FIFO", …;
// "a regular file" for a file, "nothing" when it does not exist.
std::string fileTypeName(const std::filesystem::path& path);

// The whole file, or nullopt and `error` set to "cannot read 'PATH': REASON" (the OS reason)
// or "cannot read 'PATH': it is a directory, not a file". The file is opened without
// blocking and its type checked on the open descriptor, so a FIFO swapped in between the
// check and the read cannot hang it. A file larger than `maxBytes` is refused.
std::optional<std::string> readFile(const std::filesystem::path& path, std::string& error,
                                    std::size_t maxBytes = std::numeric_limits<std::size_t>::max());

// nullopt when `path` names a regular file that can be opened for reading; else the same
// message readFile gives. For readers that must open the file themselves.
std::optional<std::string> notReadableFile(const std::filesystem::path& path);

}  // namespace ctl::base
