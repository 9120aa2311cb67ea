#include "compiler/syntax/diagnostics.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "base/utf8.h"

namespace ctl {

namespace {

bool within(const SourceRange& r, const SourceRange& outer) {
  auto before = [](int l1, int c1, int l2, int c2) { return l1 < l2 || (l1 == l2 && c1 <= c2); };
  return r.file && r.file == outer.file && before(outer.line, outer.col, r.line, r.col) &&
         before(r.endLine, r.endCol, outer.endLine, outer.endCol);
}

}  // namespace

Diagnostic& Diagnostics::error(const SourceRange& at, std::string message, DiagCode code) {
  dropping_ = false;
  diags_.push_back(
      {Severity::Error, at, std::move(message), std::string(diagCodeInfo(code).code), {}});
  return diags_.back();
}

Diagnostic& Diagnostics::warning(const SourceRange& at, std::string message, DiagCode code) {
  dropping_ = std::any_of(silenced_.begin(), silenced_.end(),
                          [&](const auto& s) { return s.second == code && within(at, s.first); });
  if (dropping_) {
    dropped_ = {};
    return dropped_;
  }
  std::string_view name = diagCodeInfo(code).code;
  Severity s = opts_.warningsAsErrors ? Severity::Error : Severity::Warning;
  if (opts_.warningsAsErrors) message += fmt::format(" [-Werror,{}]", name);
  diags_.push_back({s, at, std::move(message), std::string(name), {}});
  return diags_.back();
}

void Diagnostics::silence(const SourceRange& within, DiagCode code) {
  silenced_.emplace_back(within, code);
}

void Diagnostics::note(const SourceRange& at, std::string message) {
  if (diags_.empty() || dropping_) return;
  diags_.back().notes.push_back({Severity::Note, at, std::move(message), "", {}});
}

void Diagnostics::append(const Diagnostics& other) {
  diags_.insert(diags_.end(), other.diags_.begin(), other.diags_.end());
  dropping_ = false;
}

size_t Diagnostics::errorCount() const {
  return std::count_if(diags_.begin(), diags_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

size_t Diagnostics::warningCount() const {
  return std::count_if(diags_.begin(), diags_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Warning; });
}

static const char* severityName(Severity s) {
  switch (s) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

static std::string caretLine(std::string_view line, int col, int endCol) {
  std::string out;
  int cp = 1;
  size_t i = 0;
  int width = std::max(1, endCol - col);
  while (i < line.size() && cp < col) {
    out += line[i] == '\t' ? '\t' : ' ';
    i = base::utf8Next(line, i);
    ++cp;
  }
  out += '^';
  for (int k = 1; k < width; ++k) out += '~';
  return out;
}

static void renderOne(std::string& out, const Diagnostic& d, bool color) {
  const char* bold = color ? "\033[1m" : "";
  const char* reset = color ? "\033[0m" : "";
  const char* sev = !color                            ? ""
                    : d.severity == Severity::Error   ? "\033[1;31m"
                    : d.severity == Severity::Warning ? "\033[1;35m"
                                                      : "\033[1;36m";
  if (d.range.valid())
    out +=
        fmt::format("{}{}:{}:{}: {}", bold, d.range.file->path, d.range.line, d.range.col, reset);
  else if (d.range.file)
    out += fmt::format("{}{}: {}", bold, d.range.file->path, reset);
  out +=
      fmt::format("{}{}:{} {}{}{}\n", sev, severityName(d.severity), reset, bold, d.message, reset);
  if (d.range.valid()) {
    std::string_view line = d.range.file->line(d.range.line);
    int endCol = d.range.endLine == d.range.line ? d.range.endCol : d.range.col + 1;
    // Long lines (a 10 MB single-line file) are shown in part, never whole.
    if (line.find_first_not_of(" \t") == std::string_view::npos) {
      // An empty line (the end of the file) shows nothing worth a caret.
    } else if (line.size() > 400) {
      out += "  (line too long to show)\n";
    } else {
      out += fmt::format("  {}\n  {}\n", line, caretLine(line, d.range.col, endCol));
    }
  }
}

std::string Diagnostics::render(const Diagnostic& d, bool color) {
  std::string out;
  renderOne(out, d, color);
  for (const auto& n : d.notes) renderOne(out, n, color);
  return out;
}

static nlohmann::json toJson(const Diagnostic& d) {
  nlohmann::json j;
  j["severity"] = severityName(d.severity);
  j["message"] = d.message;
  if (!d.code.empty()) j["code"] = d.code;
  if (d.range.file) j["file"] = d.range.file->path;
  if (d.range.valid()) {
    j["line"] = d.range.line;
    j["column"] = d.range.col;
    j["endLine"] = d.range.endLine;
    j["endColumn"] = d.range.endCol;
  }
  if (!d.notes.empty()) {
    j["notes"] = nlohmann::json::array();
    for (const auto& n : d.notes) j["notes"].push_back(toJson(n));
  }
  return j;
}

void Diagnostics::print(std::ostream& out) const {
  if (opts_.json) {
    nlohmann::json arr = nlohmann::json::array();
    for (const auto& d : diags_)
      if (opts_.warnings || d.severity != Severity::Warning) arr.push_back(toJson(d));
    out << arr.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return;
  }
  size_t errors = 0, suppressed = 0;
  for (const auto& d : diags_) {
    if (d.severity == Severity::Error && ++errors > opts_.maxErrors) {
      ++suppressed;
      continue;
    }
    if (!opts_.warnings && d.severity == Severity::Warning) continue;
    out << render(d, opts_.color);
  }
  if (suppressed)
    out << fmt::format("note: {} more error{} not shown (limit {})\n", suppressed,
                       suppressed == 1 ? "" : "s", opts_.maxErrors);
}

}  // namespace ctl
