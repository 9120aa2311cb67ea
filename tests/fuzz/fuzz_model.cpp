// libFuzzer target over the Appendix A model reader (compiler/sema/appendix_a): bytes ->
// SourceFile -> readModelFile. Besides crashes, hangs and sanitizer reports, it traps
// when a diagnostic points outside the file, its message is not UTF-8, or a display's
// CSG tree breaks the limit the reader enforces. Run by tests/fuzz/smoke.sh.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "compiler/sema/appendix_a.h"
#include "compiler/syntax/diagnostics.h"
#include "table/limits.h"

namespace ctl {
namespace {

void checkDiagnostic(const SourceFile& file, const Diagnostic& d) {
  if (!isValidUtf8(d.message)) __builtin_trap();
  if (d.range.file && d.range.file != &file) __builtin_trap();
  if (d.range.valid() && (d.range.line > file.lineCount() || d.range.col < 1)) __builtin_trap();
  for (const auto& n : d.notes) checkDiagnostic(file, n);
}

int leaves(const table::CsgTree& t) {
  int n = 0;
  for (const auto& node : t.nodes) n += node.op == table::CsgOp::Leaf;
  return n;
}

}  // namespace
}  // namespace ctl

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ctl::SourceFile file("fuzz.mdl", std::string(reinterpret_cast<const char*>(data), size));
  (void)ctl::looksLikeModelFile(file);
  ctl::Diagnostics diags;
  const ctl::ModelFile model = ctl::readModelFile(file, diags);
  for (const auto& d : diags.all()) ctl::checkDiagnostic(file, d);
  for (const auto& part : model.model.parts)
    if (ctl::leaves(part.shape) > ctl::table::kMaxCsgLeaves) __builtin_trap();
  std::ostringstream text;
  diags.print(text);
  return 0;
}
