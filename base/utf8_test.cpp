// UTF-8 (base/utf8.h): sequences checked as RFC 3629 says; stepping, cutting and counting
// by character.
#include "base/utf8.h"

#include <gtest/gtest.h>

namespace ctl::base {
namespace {

TEST(Utf8, SequenceLengths) {
  EXPECT_EQ(utf8SequenceLength("a", 0), 1u);
  EXPECT_EQ(utf8SequenceLength("\xc3\xa9", 0), 2u);          // é
  EXPECT_EQ(utf8SequenceLength("\xe2\x82\xac", 0), 3u);      // €
  EXPECT_EQ(utf8SequenceLength("\xf0\x9f\x99\x82", 0), 4u);  // 🙂
  EXPECT_EQ(utf8SequenceLength("\x80", 0), 0u);              // a lone continuation byte
  EXPECT_EQ(utf8SequenceLength("\xc0\xaf", 0), 0u);          // overlong '/'
  EXPECT_EQ(utf8SequenceLength("\xe0\x80\xaf", 0), 0u);      // overlong, 3 bytes
  EXPECT_EQ(utf8SequenceLength("\xed\xa0\x80", 0), 0u);      // a surrogate
  EXPECT_EQ(utf8SequenceLength("\xf4\x90\x80\x80", 0), 0u);  // past U+10FFFF
  EXPECT_EQ(utf8SequenceLength("\xe2\x82", 0), 0u);          // truncated
}

TEST(Utf8, Validity) {
  EXPECT_TRUE(isValidUtf8(""));
  EXPECT_TRUE(isValidUtf8("caf\xc3\xa9 \xf4\x8f\xbf\xbf"));  // U+10FFFF is valid
  EXPECT_FALSE(isValidUtf8("caf\xc3"));
  EXPECT_FALSE(isValidUtf8("\xff"));
}

TEST(Utf8, StepsCutsAndCountsByCharacter) {
  const std::string_view s = "a\xc3\xa9\xe2\x82\xac!";  // a é € !
  EXPECT_EQ(utf8Next(s, 0), 1u);
  EXPECT_EQ(utf8Next(s, 1), 3u);
  EXPECT_EQ(utf8Next(s, 3), 6u);
  EXPECT_EQ(utf8Next("\x80\x80x", 0), 2u);  // malformed: still moves on
  EXPECT_EQ(utf8Floor(s, 2), 1u);
  EXPECT_EQ(utf8Floor(s, 5), 3u);
  EXPECT_EQ(utf8Floor(s, 6), 6u);
  EXPECT_EQ(utf8Floor(s, s.size()), s.size());
  EXPECT_EQ(utf8CodePoints(s), 4u);
  EXPECT_TRUE(isUtf8Continuation('\x80'));
  EXPECT_FALSE(isUtf8Continuation('a'));
}

}  // namespace
}  // namespace ctl::base
