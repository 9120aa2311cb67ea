// The render form's limits are the table's (table/limits.h), the same that
// `ctl render --samples` checks.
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

std::string withSamples(int n) {
  return fmt::format("scene \"t\" {{ start 1; end 10 }}\nrender {{ samples {} }}\n", n);
}

TEST(RenderForm, SampleLimitsAreTheTables) {
  EXPECT_TRUE(checks(withSamples(1)));
  EXPECT_TRUE(checks(withSamples(ctl::table::kMaxSamples)));
  EXPECT_FALSE(checks(withSamples(0)));
  EXPECT_FALSE(checks(withSamples(ctl::table::kMaxSamples + 1)));
}

}  // namespace
