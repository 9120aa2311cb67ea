// libFuzzer target over the front end: bytes -> SourceFile -> parse (-> check).
// Besides crashes, hangs and sanitizer reports, it traps when a diagnostic points
// outside the file or its message is not UTF-8. Run by tests/fuzz/smoke.sh.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "compiler/syntax/diagnostics.h"
#include "compiler/syntax/parse.h"

namespace ctl {
namespace {

void checkDiagnostic(const SourceFile& file, const Diagnostic& d) {
  if (!isValidUtf8(d.message)) __builtin_trap();
  if (d.range.file && d.range.file != &file) __builtin_trap();
  if (d.range.valid() && (d.range.line > file.lineCount() || d.range.col < 1)) __builtin_trap();
  for (const auto& n : d.notes) checkDiagnostic(file, n);
}

}  // namespace
}  // namespace ctl

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ctl::SourceFile file("fuzz.ctl", std::string(reinterpret_cast<const char*>(data), size));
  ctl::Diagnostics diags;
  ctl::ast::File tree = ctl::parse(file, diags);
  // Each later phase of the front end is one more call here, e.g. ctl::check(tree, diags);
  (void)tree;

  for (const auto& d : diags.all()) ctl::checkDiagnostic(file, d);
  // Rendering is part of the front end too: text with carets, and JSON.
  std::ostringstream text, json;
  diags.print(text);
  ctl::DiagnosticOptions jsonOptions;
  jsonOptions.json = true;
  ctl::Diagnostics asJson(jsonOptions);
  for (const auto& d : diags.all()) asJson.error(d.range, "") = d;
  asJson.print(json);
  return 0;
}
