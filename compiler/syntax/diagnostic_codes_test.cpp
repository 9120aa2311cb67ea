// The registry of diagnostic codes is well formed, and a statement's `nowarn`
// silences exactly its code inside its range.
#include "compiler/syntax/diagnostic_codes.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "compiler/syntax/diagnostics.h"

namespace ctl {
namespace {

TEST(DiagnosticCodes, EveryCodeIsUniqueAndWrittenInLowerCaseWithHyphens) {
  std::set<std::string_view> seen;
  for (const auto& c : diagCodes()) {
    EXPECT_TRUE(seen.insert(c.code).second) << c.code;
    ASSERT_FALSE(c.code.empty());
    for (char ch : c.code)
      EXPECT_TRUE((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-') << c.code;
    EXPECT_NE(c.code.front(), '-');
    EXPECT_NE(c.code.back(), '-');
    EXPECT_FALSE(c.doc.empty()) << c.code;
    EXPECT_NE(c.severity, Severity::Note) << c.code;
  }
  EXPECT_GT(seen.size(), 60u);
}

TEST(DiagnosticCodes, LookupsAgreeWithTheTable) {
  for (const auto& c : diagCodes()) {
    EXPECT_EQ(diagCodeInfo(c.id).code, c.code);
    ASSERT_TRUE(diagCodeNamed(c.code).has_value()) << c.code;
    EXPECT_EQ(*diagCodeNamed(c.code), c.id);
  }
  EXPECT_EQ(diagCodeInfo(DiagCode::None).code, "");
  EXPECT_EQ(diagCodeInfo(DiagCode::SuddenHalt).code, "sudden-halt");
  EXPECT_EQ(diagCodeInfo(DiagCode::ShotGap).severity, Severity::Warning);
  EXPECT_FALSE(diagCodeNamed("no-such-code").has_value());
}

TEST(DiagnosticCodes, ADiagnosticCarriesItsCodeAsWritten) {
  SourceFile f("a.ctl", "scene \"s\"\n");
  Diagnostics d;
  d.error(SourceRange{&f, 1, 1, 1, 6}, "m", DiagCode::UnknownStatement);
  d.error(SourceRange{&f, 1, 1, 1, 6}, "m");
  ASSERT_EQ(d.all().size(), 2u);
  EXPECT_EQ(d.all()[0].code, "unknown-statement");
  EXPECT_EQ(d.all()[1].code, "");
}

TEST(DiagnosticCodes, SilencingDropsOnlyThatCodeInsideTheRange) {
  SourceFile f("a.ctl", "line one\nline two is longer\nline three\n");
  Diagnostics d;
  SourceRange stmt{&f, 2, 1, 2, 19};
  d.silence(stmt, DiagCode::SuddenHalt);
  d.warning(SourceRange{&f, 2, 6, 2, 9}, "inside, silenced", DiagCode::SuddenHalt);
  d.note(SourceRange{&f, 1, 1, 1, 5}, "its note goes with it");
  d.warning(SourceRange{&f, 2, 6, 2, 9}, "inside, another code", DiagCode::LawRejected);
  d.note(SourceRange{&f, 1, 1, 1, 5}, "kept note");
  d.warning(SourceRange{&f, 3, 1, 3, 5}, "outside", DiagCode::SuddenHalt);
  d.warning(SourceRange{&f, 2, 10, 3, 2}, "runs past the range", DiagCode::SuddenHalt);
  ASSERT_EQ(d.all().size(), 3u);
  EXPECT_EQ(d.all()[0].message, "inside, another code");
  ASSERT_EQ(d.all()[0].notes.size(), 1u);
  EXPECT_EQ(d.all()[0].notes[0].message, "kept note");
  EXPECT_EQ(d.all()[1].message, "outside");
  EXPECT_EQ(d.all()[2].message, "runs past the range");
  EXPECT_EQ(d.warningCount(), 3u);
}

}  // namespace
}  // namespace ctl
