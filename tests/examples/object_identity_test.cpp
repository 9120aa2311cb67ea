// Object identity in the table is the object's name (issue 16): adding a camera at the top
// of a script adds that camera's lines to the table and changes no other line, so a diff
// of the two tables shows only what changed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "base/file_read.h"
#include "table/table.h"
#include "tests/support/compiled_script.h"

namespace ctl {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The lines a minimal line diff of a → b removes and adds (a longest common subsequence).
struct Diff {
  std::vector<std::string> removed, added;
};
Diff diff(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::vector<int>> lcs(a.size() + 1, std::vector<int>(b.size() + 1, 0));
  for (size_t i = a.size(); i-- > 0;)
    for (size_t j = b.size(); j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  Diff d;
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && a[i] == b[j]) {
      ++i, ++j;
    } else if (j < b.size() && (i == a.size() || lcs[i][j + 1] >= lcs[i + 1][j])) {
      d.added.push_back(b[j++]);
    } else {
      d.removed.push_back(a[i++]);
    }
  }
  return d;
}

TEST(ObjectIdentity, AddingACameraAtTheTopChangesOnlyItsOwnLines) {
  const std::filesystem::path script =
      std::filesystem::path(CTL_TEST_DATA) / "golden/compile/keys_cast_lights.ctl";
  std::string error;
  const auto text = base::readFile(script, error);
  ASSERT_TRUE(text) << error;
  const table::Table before = test_support::compiledTable("wake.ctl", *text);
  const table::Table after =
      test_support::compiledTable("wake.ctl", "camera top { at (5, 5, -5) }\n" + *text);
  ASSERT_FALSE(before.rows.empty());
  ASSERT_EQ(after.objects.size(), before.objects.size() + 1);
  ASSERT_EQ(after.objects[0].name, "top");  // script order: first, where it was written

  const Diff d = diff(lines(table::write(before)), lines(table::write(after)));
  EXPECT_TRUE(d.removed.empty()) << d.removed.front();
  // Its object line and one row per frame, 1..8: nothing else.
  const int frames = before.lastFrame - before.firstFrame + 1;
  ASSERT_EQ(frames, 8);
  EXPECT_EQ(d.added.size(), size_t(1 + frames));
  EXPECT_EQ(d.added.front(), "object top camera -");
  for (size_t i = 1; i < d.added.size(); ++i)
    EXPECT_EQ(d.added[i].rfind(std::to_string(int(i)) + " top ", 0), 0u) << d.added[i];
}

}  // namespace
}  // namespace ctl
