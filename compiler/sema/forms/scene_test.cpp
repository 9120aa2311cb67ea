// The scene form's limits are the table's (table/limits.h), the same that every
// command's --width checks: what a script accepts, the command line accepts too.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "compiler/sema/check.h"
#include "table/limits.h"

namespace {

bool checks(const std::string& text) {
  ctl::SourceSet sources;
  ctl::Diagnostics diags;
  return ctl::checkText("limits.ctl", text, sources, diags).has_value();
}

std::string withWidth(int w) {
  return fmt::format("scene \"t\" {{ start 1; end 10; width {} }}\n", w);
}

TEST(SceneForm, WidthLimitsAreTheTables) {
  EXPECT_TRUE(checks(withWidth(ctl::table::kMinWidth)));
  EXPECT_TRUE(checks(withWidth(ctl::table::kMaxWidth)));
  EXPECT_FALSE(checks(withWidth(ctl::table::kMinWidth - 1)));
  EXPECT_FALSE(checks(withWidth(ctl::table::kMaxWidth + 1)));
}

}  // namespace
