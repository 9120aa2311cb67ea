#include "compiler/syntax/diagnostics.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

namespace ctl {

Diagnostic& Diagnostics::error(const SourceRange& at, std::string message, std::string code) {
  diags_.push_back({Severity::Error, at, std::move(message), std::move(code), {}});
  return diags_.back();
}

Diagnostic& Diagnostics::warning(const SourceRange& at, std::string message, std::string code) {
  Severity s = opts_.warningsAsErrors ? Severity::Error : Severity::Warning;
  if (opts_.warningsAsErrors) message += fmt::format(" [-Werror,{}]", code);
  diags_.push_back({s, at, std::move(message), std::move(code), {}});
  return diags_.back();
}

void Diagnostics::note(const SourceRange& at, std::string message) {
  if (diags_.empty()) return;
  diags_.back().notes.push_back({Severity::Note, at, std::move(message), "", {}});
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

// Byte length of the UTF-8 sequence starting with c (1 for anything invalid).
static size_t utf8Length(unsigned char c) {
  if (c < 0x80) return 1;
  if ((c >> 5) == 0x6) return 2;
  if ((c >> 4) == 0xe) return 3;
  if ((c >> 3) == 0x1e) return 4;
  return 1;
}

static std::string caretLine(std::string_view line, int col, int endCol) {
  std::string out;
  int cp = 1;
  size_t i = 0;
  int width = std::max(1, endCol - col);
  while (i < line.size() && cp < col) {
    out += line[i] == '\t' ? '\t' : ' ';
    i += utf8Length(static_cast<unsigned char>(line[i]));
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
