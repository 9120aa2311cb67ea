// The front end's second phase: load a script and its imports, interpret every
// statement (compiler/forms), resolve names and check values. Returns the
// checked Program, or nothing when there were errors.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/program.h"
#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

// Owns every loaded file and tree; diagnostics point into it, so keep it alive
// while they are printed.
struct SourceSet {
  std::vector<std::unique_ptr<SourceFile>> files;
  std::vector<std::unique_ptr<ast::File>> trees;
};

struct CheckOptions {
  // Where `import "x"` looks after the importing file's folder; the stdlib
  // root's parent is always last so `import "stdlib/…"` works.
  std::vector<std::string> searchPath;
  // The script is to be planned (compile, render, …), so it needs a scene: without
  // one it is an error before any work, not an empty table. `ctl check` leaves it
  // off: a file without a scene is a library to import.
  bool requireScene = false;
};

// The stdlib folder: $CTL_STDLIB, else the one next to the executable's share
// dir, else the source tree's.
std::string stdlibRoot();

std::optional<Program> check(const std::string& path, SourceSet& sources, Diagnostics& diags,
                             const CheckOptions& options = {});

// For tests and `ctl fmt`: check text as if it were the file `path`.
std::optional<Program> checkText(const std::string& path, std::string text, SourceSet& sources,
                                 Diagnostics& diags, const CheckOptions& options = {});

}  // namespace ctl
