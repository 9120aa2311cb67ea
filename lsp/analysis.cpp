#include "lsp/analysis.h"

#include <set>

#include "compiler/plan/plan.h"

namespace ctl::lsp {

namespace {

// The codes the lexer and parser report: a document with one of these has no tree
// worth navigating (parse() returns an empty one).
bool isParseError(const Diagnostic& d) {
  static const std::set<std::string> codes = {"unreadable",    "file-too-large", "invalid-utf8",
                                              "bad-character", "internal",       "string-escape",
                                              "number-range",  "syntax",         "too-deep"};
  return d.severity == Severity::Error && codes.count(d.code) > 0;
}

}  // namespace

std::unique_ptr<Analysis> analyze(const std::string& path, std::string text,
                                  const CheckOptions& options) {
  auto a = std::make_unique<Analysis>();
  a->path = path;
  a->program = checkText(path, std::move(text), a->sources, a->diags, options);
  a->parsed = true;
  for (const auto& d : a->diags.all())
    if (d.range.file == a->file() && isParseError(d)) a->parsed = false;
  a->symbols = indexSymbols(a->sources);
  return a;
}

const PlannedScene* Analysis::planned() {
  if (!planTried_) {
    planTried_ = true;
    if (program && program->scene.range.valid()) {
      planned_ = std::make_unique<PlannedScene>();
      planned_->table = plan(*program, planned_->diags, &planned_->provenance);
      if (!planned_->table) planned_.reset();
    }
  }
  return planned_.get();
}

}  // namespace ctl::lsp
