// Statement forms: what each head word means, which values it takes and which
// nested statements it allows (the grammar is uniform; this is the language).
// Unknown or misspelt words, repeated properties and values out of range are
// errors at their location, never silent defaults (pbrt's ReportUnused).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/sema/program.h"
#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

struct Declaration {
  std::string kind;  // "material", "model", "cast member", ...
  SourceRange range;
  bool fromModelFile = false;  // a material read from an Appendix A file (compiler/model_import)
};

// One form in one context, as the forms themselves give it: its word, its usage line
// and a one-line doc (for `ctl help forms`, docs/language.md §12 and editors' hover).
struct FormDoc {
  std::string context, word, usage, doc;
};

struct ModelFileUse;  // compiler/sema/model_import.h
namespace forms {
struct Form;  // compiler/sema/forms/form.h
}

struct FormContext {
  Program& program;
  Diagnostics& diags;
  std::map<std::string, Declaration>& names;  // one namespace for every named entity
  std::string directory;                      // of the file being read, for relative paths
  bool sceneSeen = false;
  // Opens an Appendix A file named in a script (`model NAME from "file"`, a set's
  // `lights from "file"`), read once however often it is named; reports a file not
  // found or unreadable at `at` and returns null.
  std::function<ModelFileUse*(const std::string& name, const SourceRange& at)> openModelFile;
  // When set, every block's forms add themselves here, by context (formDocs).
  std::vector<FormDoc>* catalogue = nullptr;
  // The top-level forms, made by the first `declare` (their handlers hold only this
  // context): a large script's statements do not each build them again.
  std::shared_ptr<const std::vector<forms::Form>> topLevelForms;
};

// Interprets one top-level statement (not `import`, which the loader handles).
void declare(const ast::Stmt& stmt, FormContext& ctx);

// The frame rate a `scene` statement's block gives, when it is valid (the `fps`
// form reports one that is not). It is read before any statement is interpreted:
// statements anywhere may give times in seconds, which it converts.
std::optional<double> sceneFps(const ast::Stmt& scene);

// The top-level statement words, for "did you mean".
const std::vector<std::string>& topLevelWords();

// Every context's forms, read from the forms themselves (the one source of the
// language's statements; docs/language.md §12 is checked against it), in the order a
// script meets them. Contexts: "top level", "scene", "material", "model", "primitive",
// "set", "light" (every type's), "cast member", "camera", "track", "path of", "render".
std::vector<FormDoc> formDocs();

// Every context's statement words (formDocs' words, by context).
std::map<std::string, std::set<std::string>> formVocabulary();

}  // namespace ctl
