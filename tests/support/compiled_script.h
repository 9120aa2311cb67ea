// The script → table fixture that runtime tests and benches share: a script's text (or
// file) checked and planned into its animation table, the diagnostics kept as text for the
// failure message. Linked only by tests and benches; it links the compiler.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "table/table.h"

namespace ctl::test_support {

struct CompiledScript {
  std::optional<table::Table> table;  // nullopt when the script has errors
  std::string diagnostics;            // every diagnostic, as `ctl check` prints them
};

// `text` checked as the file `name` (imports resolve from the working folder and the stdlib).
CompiledScript compileScript(const std::string& name, std::string text);

// The script file at `path` (read through base/file_read).
CompiledScript compileScriptFile(const std::filesystem::path& path);

// For GoogleTest tests: the table, or an empty one after a test failure that shows the
// diagnostics.
table::Table compiledTable(const std::string& name, std::string text);

}  // namespace ctl::test_support
