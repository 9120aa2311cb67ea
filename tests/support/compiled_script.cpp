#include "tests/support/compiled_script.h"

#include <gtest/gtest.h>

#include <sstream>

#include "base/file_read.h"
#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"

namespace ctl::test_support {

CompiledScript compileScript(const std::string& name, std::string text) {
  SourceSet sources;
  Diagnostics diags;
  CompiledScript out;
  auto program = checkText(name, std::move(text), sources, diags);
  if (program) out.table = plan(*program, diags);
  if (diags.hasErrors()) out.table.reset();
  std::ostringstream os;
  diags.print(os);
  out.diagnostics = os.str();
  return out;
}

CompiledScript compileScriptFile(const std::filesystem::path& path) {
  std::string error;
  std::optional<std::string> text = base::readFile(path, error);
  if (!text) return {std::nullopt, error};
  return compileScript(path.string(), std::move(*text));
}

table::Table compiledTable(const std::string& name, std::string text) {
  CompiledScript c = compileScript(name, std::move(text));
  if (!c.table) {
    ADD_FAILURE() << name << " does not compile:\n" << c.diagnostics;
    return {};
  }
  return std::move(*c.table);
}

}  // namespace ctl::test_support
