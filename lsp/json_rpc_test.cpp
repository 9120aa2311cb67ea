#include "lsp/json_rpc.h"

#include <gtest/gtest.h>

namespace ctl::lsp {
namespace {

std::vector<Json> decodeAll(FrameDecoder& d) {
  std::vector<Json> out;
  Json m;
  while (d.next(m)) out.push_back(m);
  return out;
}

TEST(JsonRpc, EncodesContentLengthInBytes) {
  // "é" is two bytes: the length counts bytes, not characters.
  EXPECT_EQ(encodeMessage(Json{{"a", "é"}}), "Content-Length: 10\r\n\r\n{\"a\":\"é\"}");
}

TEST(JsonRpc, DecodesMessagesSplitAnywhere) {
  std::string bytes = encodeMessage({{"id", 1}}) + encodeMessage({{"id", 2}});
  // Byte by byte: each message comes out once it is whole, not before.
  FrameDecoder d;
  std::vector<Json> got;
  for (char c : bytes) {
    d.feed(std::string_view(&c, 1));
    for (auto& m : decodeAll(d)) got.push_back(m);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0]["id"], 1);
  EXPECT_EQ(got[1]["id"], 2);
  EXPECT_TRUE(d.errors().empty());
}

TEST(JsonRpc, ReadsOtherHeadersAndAnyCase) {
  FrameDecoder d;
  d.feed("content-length: 2\r\nContent-Type: application/vscode-jsonrpc; charset=utf-8\r\n\r\n{}");
  auto got = decodeAll(d);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(got[0].is_object());
}

TEST(JsonRpc, ABadMessageIsAnErrorAndTheNextOneStillArrives) {
  FrameDecoder d;
  d.feed("Content-Length: 5\r\n\r\n{nope" + encodeMessage({{"id", 7}}));
  auto got = decodeAll(d);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["id"], 7);
  ASSERT_EQ(d.errors().size(), 1u);
  EXPECT_EQ(d.errors().front(), "a message body that is not JSON");
}

TEST(JsonRpc, AHeaderWithoutLengthIsSkipped) {
  FrameDecoder d;
  d.feed("X-Other: 1\r\n\r\n" + encodeMessage({{"id", 3}}));
  auto got = decodeAll(d);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0]["id"], 3);
  EXPECT_EQ(d.errors().front(), "a message header without Content-Length");
}

TEST(JsonRpc, AHugeOrNonNumericLengthIsRefused) {
  FrameDecoder d;
  d.feed("Content-Length: 99999999999\r\n\r\nContent-Length: x2\r\n\r\n");
  EXPECT_TRUE(decodeAll(d).empty());
  EXPECT_EQ(d.errors().size(), 2u);
}

}  // namespace
}  // namespace ctl::lsp
