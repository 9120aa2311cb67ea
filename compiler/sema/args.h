// A cursor over one statement's values, for the statement forms: each accessor
// consumes what it matches or reports one error at the value's location. The
// first error ends the statement (one message per mistake, not a cascade).
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/sema/program.h"
#include "compiler/sema/units.h"
#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {
using decl::Duration;
using decl::FrameRange;
using decl::Rgb;
using decl::Vec2;
using decl::Vec3;

class Args {
 public:
  Args(const ast::Stmt& s, Diagnostics& d, Units u) : stmt_(s), diags_(d), units_(u) {}

  bool ok() const { return !failed_; }
  bool done() const { return pos_ >= stmt_.values.size(); }
  const ast::Value* peek(size_t ahead = 0) const;
  bool peekWord(const char* w, size_t ahead = 0) const;
  bool peekNumber() const;
  bool acceptWord(const char* w);
  bool acceptArrow();
  // Where the next value is (or the statement's end).
  SourceRange here() const;

  std::optional<std::string> word(const char* what);
  std::optional<std::string> oneOf(const std::vector<std::string>& words, const char* what);
  std::optional<double> number(const char* what);
  std::optional<double> numberIn(const char* what, double lo, double hi);
  std::optional<int> integer(const char* what, int lo, int hi);
  std::optional<double> angle(const char* what);  // `30deg` or `30 deg`
  // `12 frames`, `2 s`, `1.5 seconds`, as written: resolve converts it to frames.
  std::optional<Duration> duration(const char* what);
  std::optional<FrameRange> frames();  // after `frames A..B` or `frame N`
  std::optional<Vec3> vec3(const char* what);
  std::optional<Vec2> vec2(const char* what);
  std::optional<Rgb> rgb(const char* what);
  std::optional<Vec3> scaleValue(const char* what);  // `s` or `(sx, sy, sz)`
  std::optional<std::string> string(const char* what);
  std::optional<double> percent(const char* what);  // `25%`
  // Reports any values left over: "unexpected 'x' in 'head' (usage: …)", quoting
  // the statement's usage (its form's, set by the dispatch).
  void finish();
  void setUsage(std::string_view usage) { usage_ = usage; }

  void fail(const SourceRange& at, std::string message, DiagCode code = DiagCode::BadValue);
  // When the next value is a word one typo from a word the form looked for here
  // (`frams` where `frames` may go), reports "did you mean" and returns true.
  bool failMisspelt();
  // The statement words of the enclosing block, so that a leftover value that is
  // one of them reads as a missing separator (`start 1 end 100`).
  void setStatementWords(const std::vector<std::string>* words) { statementWords_ = words; }
  const ast::Stmt& stmt() const { return stmt_; }
  const Units& units() const { return units_; }
  Diagnostics& diags() { return diags_; }

 private:
  std::string describe(const ast::Value& v) const;
  void expected(const char* what);

  const ast::Stmt& stmt_;
  Diagnostics& diags_;
  Units units_;
  size_t pos_ = 0;
  bool failed_ = false;
  const std::vector<std::string>* statementWords_ = nullptr;
  std::string_view usage_;  // the form's, which outlives the statement's Args
  // The words peekWord/acceptWord looked for at value `triedAt_`, for failMisspelt.
  mutable std::vector<std::string> tried_;
  mutable size_t triedAt_ = 0;
};

std::string describeValue(const ast::Value& v);

}  // namespace ctl
