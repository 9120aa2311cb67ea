// One check of one open document: the compiler's front end run on the editor's text
// (compiler/sema/check.h's checkText, as `ctl check` runs it), with what it loaded,
// what it reported and the names it found. The plan (for hovers on motion segments
// and keyed parameters) is made only when first asked for.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "compiler/plan/provenance.h"
#include "compiler/sema/check.h"
#include "lsp/symbol_index.h"
#include "table/table.h"

namespace ctl::lsp {

struct PlannedScene {
  std::optional<table::Table> table;
  Provenance provenance;
  Diagnostics diags;  // what planning added (`ctl compile`'s warnings): the verifier's findings
};

struct Analysis {
  std::string path;
  SourceSet sources;
  Diagnostics diags;
  std::optional<Program> program;
  SymbolIndex symbols;
  bool parsed = false;  // the document itself parsed without errors

  const SourceFile* file() const {
    return sources.files.empty() ? nullptr : sources.files[0].get();
  }
  const ast::File* tree() const { return sources.trees.empty() ? nullptr : sources.trees[0].get(); }
  // The checked program planned, with provenance; null without a program or a scene.
  const PlannedScene* planned();

 private:
  std::unique_ptr<PlannedScene> planned_;
  bool planTried_ = false;
};

// Checks `text` as the file `path` (its imports are read from disk).
std::unique_ptr<Analysis> analyze(const std::string& path, std::string text,
                                  const CheckOptions& options);

}  // namespace ctl::lsp
