#include "table/frame_list.h"

#include <gtest/gtest.h>

namespace ctl::table {
namespace {

std::vector<int> frames(const std::string& spec) {
  std::string error;
  auto f = parseFrameList(spec, error);
  EXPECT_TRUE(f) << error;
  return f.value_or(std::vector<int>{});
}

TEST(FrameList, InClosedForm) {
  EXPECT_EQ(frames("1-10x3"), (std::vector<int>{1, 4, 7, 10}));
  EXPECT_EQ(frames("1-9x3"), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(frames("5"), (std::vector<int>{5}));
  EXPECT_EQ(frames("3-5,1,4"), (std::vector<int>{1, 3, 4, 5}));
  EXPECT_EQ(frames("1-420x2,500").size(), 211u);
  EXPECT_EQ(frames("1-420x2,500").back(), 500);
  EXPECT_EQ(frames("0-0"), (std::vector<int>{0}));
}

TEST(FrameList, ScriptsRangesAndNegativeFrames) {
  EXPECT_EQ(frames("1..4"), (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(frames("1..9x4"), (std::vector<int>{1, 5, 9}));
  EXPECT_EQ(frames("-3"), (std::vector<int>{-3}));
  EXPECT_EQ(frames("-5--3"), (std::vector<int>{-5, -4, -3}));
  EXPECT_EQ(frames("-2..1"), (std::vector<int>{-2, -1, 0, 1}));
}

TEST(FrameList, BadListsSayWhy) {
  struct Case {
    const char* spec;
    const char* why;
  } cases[] = {
      {"", "is empty"},         {"1-", "not a range"},          {"a", "not a frame number"},
      {"1,,2", "not a frame"},  {"5-1", "ends before it"},      {"1-10x0", "step below 1"},
      {"1-10x", "bad step"},    {"1-10y2", "not a range"},      {"1...3", "not a range"},
      {"1 - 3", "not a range"}, {"1-3,", "not a frame number"}, {"5..1", "ends before it"}};
  for (const auto& c : cases) {
    std::string error;
    EXPECT_FALSE(parseFrameList(c.spec, error)) << c.spec;
    EXPECT_NE(error.find(c.why), std::string::npos) << c.spec << ": " << error;
    EXPECT_NE(error.find("FIRST..LAST"), std::string::npos) << error;  // says what to write
  }
}

TEST(FrameList, HugeListsAreRefusedBeforeAnythingIsAllocated) {
  std::string error;
  EXPECT_FALSE(parseFrameList("1-2147483647", error));  // past the number range
  EXPECT_FALSE(parseFrameList("1-2000000000", error));  // in range, but too many frames
  EXPECT_NE(error.find("holds more than 10000000 frames"), std::string::npos) << error;
  EXPECT_TRUE(parseFrameList("1-2000000000x1000", error)) << error;  // 2 million: fine
  auto edge = parseFrameList("1-10000000", error);
  ASSERT_TRUE(edge);
  EXPECT_EQ(edge->size(), kMaxListedFrames);
  EXPECT_FALSE(parseFrameList("1-10000000,0", error));  // one past the limit
}

}  // namespace
}  // namespace ctl::table
