// One diagnostics engine for lexer, parser, semantic checks and the motion
// verifier (clox/Lua: every message goes through one function that knows the
// location). Rendered as `file:line:col: error: message`, the source line and a
// caret, or as JSON.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "compiler/syntax/diagnostic_codes.h"
#include "compiler/syntax/source.h"

namespace ctl {

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;  // may be invalid (no location: e.g. a file that cannot be read)
  std::string message;
  std::string code;  // its stable code (compiler/syntax/diagnostic_codes.h), or ""
  std::vector<Diagnostic> notes;
};

struct DiagnosticOptions {
  bool warningsAsErrors = false;
  bool json = false;
  size_t maxErrors = 20;  // after this many errors the rest are counted, not printed
  bool color = false;
  bool warnings = true;  // print warnings (`--quiet` prints errors only)
};

class Diagnostics {
 public:
  explicit Diagnostics(DiagnosticOptions opts = {}) : opts_(opts) {}

  Diagnostic& error(const SourceRange& at, std::string message, DiagCode code = DiagCode::None);
  Diagnostic& warning(const SourceRange& at, std::string message, DiagCode code);
  // Adds a note to the most recent diagnostic ("first defined here").
  void note(const SourceRange& at, std::string message);
  // Drops every later warning with this code inside `within` (a statement's
  // `nowarn CODE`), with its notes.
  void silence(const SourceRange& within, DiagCode code);

  // Another set's diagnostics, after these, in their order (a parse's window, made
  // apart with these options: compiler/syntax/parse.cpp).
  void append(const Diagnostics& other);
  const DiagnosticOptions& options() const { return opts_; }
  size_t errorCount() const;
  size_t warningCount() const;
  bool hasErrors() const { return errorCount() > 0; }
  bool tooManyErrors() const { return errorCount() >= opts_.maxErrors; }
  const std::vector<Diagnostic>& all() const { return diags_; }
  void clear() { diags_.clear(); }

  // Text: each diagnostic with its source line and caret; JSON: one array.
  void print(std::ostream& out) const;
  static std::string render(const Diagnostic& d, bool color = false);

 private:
  DiagnosticOptions opts_;
  std::vector<Diagnostic> diags_;
  std::vector<std::pair<SourceRange, DiagCode>> silenced_;
  bool dropping_ = false;  // the last warning was silenced: so are its notes
  Diagnostic dropped_;
};

}  // namespace ctl
