// The planned table is canonical: every example, planned as `ctl compile` does, is the
// table its text reads back as (operator==), and its text survives a read and a write
// byte for byte. So `ctl render FILE.ctl` renders the planned table as it is and gets the
// frames `ctl render FILE.table` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"
#include "table/table.h"

namespace ctl {
namespace {

namespace fs = std::filesystem;

// Every example with a scene: the ones `tests/examples` renders.
std::vector<fs::path> scenes() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(CTL_EXAMPLES)) {
    if (e.path().extension() != ".ctl") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string s = "\n" + text.str();
    if (s.find("\nscene ") != std::string::npos) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CanonicalTable, EveryExamplePlansToTheTableItsTextReadsBackAs) {
  const auto files = scenes();
  ASSERT_GE(files.size(), 10u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    SourceSet sources;
    Diagnostics diags;
    auto program = check(file.string(), sources, diags);
    std::optional<table::Table> t;
    if (program) t = plan(*program, diags);
    ASSERT_TRUE(t) << "does not plan";
    const std::string text = table::write(*t);
    table::ReadError err;
    auto back = table::read(text, err);
    ASSERT_TRUE(back) << err.line << ": " << err.message;
    EXPECT_TRUE(*back == *t) << "the planned table differs from its text read back";
    EXPECT_EQ(table::write(*back), text);
  }
}

}  // namespace
}  // namespace ctl
