#include "lsp/position.h"

#include <gtest/gtest.h>

namespace ctl::lsp {
namespace {

TEST(Position, Utf16CountsSurrogatePairsAsTwo) {
  // "é" (2 bytes, 1 unit), "𝄞" (4 bytes, 2 units), then "x".
  std::string line = "é𝄞x";
  EXPECT_EQ(utf16Column(line, 1), 0);
  EXPECT_EQ(utf16Column(line, 2), 1);
  EXPECT_EQ(utf16Column(line, 3), 3);
  EXPECT_EQ(utf16Column(line, 4), 4);
  EXPECT_EQ(codePointColumn(line, 0), 1);
  EXPECT_EQ(codePointColumn(line, 1), 2);
  EXPECT_EQ(codePointColumn(line, 3), 3);
  EXPECT_EQ(codePointColumn(line, 4), 4);
}

TEST(Position, RangesBecomeZeroBased) {
  SourceFile f("a.ctl", "cast chief = robot\n");
  SourceRange r{&f, 1, 6, 1, 11};
  EXPECT_EQ(toLspRange(r), Json::parse(R"({"start":{"line":0,"character":5},
                                           "end":{"line":0,"character":10}})"));
  EXPECT_TRUE(contains(r, 1, 11));  // just after the word still finds it
  EXPECT_FALSE(contains(r, 1, 12));
  // No place: the file's first character.
  EXPECT_EQ(toLspRange(SourceRange{&f, 0, 0, 0, 0})["start"]["line"], 0);
}

TEST(Position, FileUrisRoundTrip) {
  EXPECT_EQ(uriToPath("file:///tmp/a%20b/c.ctl"), "/tmp/a b/c.ctl");
  EXPECT_EQ(pathToUri("/tmp/a b/c.ctl"), "file:///tmp/a%20b/c.ctl");
  EXPECT_EQ(uriToPath(pathToUri("/x/é.ctl")), "/x/é.ctl");
}

}  // namespace
}  // namespace ctl::lsp
