#include "lsp/stdio_loop.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace ctl::lsp {
namespace {

// The loop on real pipes: a whole session written beforehand, read back after it ends.
int runSession(const std::string& input, std::vector<Json>& replies) {
  int in[2], out[2];
  if (pipe(in) != 0 || pipe(out) != 0) return -1;
  // The session is small: it fits in the pipes' buffers, so one thread suffices.
  EXPECT_EQ(write(in[1], input.data(), input.size()), ssize_t(input.size()));
  close(in[1]);
  // A debounce no test machine outlasts: no publication falls due mid-session.
  ServerOptions options;
  options.debounce = std::chrono::seconds(60);
  int code = serve(in[0], out[1], options);
  close(in[0]);
  close(out[1]);
  std::string bytes;
  char buf[4096];
  for (ssize_t n; (n = read(out[0], buf, sizeof buf)) > 0;) bytes.append(buf, size_t(n));
  close(out[0]);
  FrameDecoder d;
  d.feed(bytes);
  Json m;
  while (d.next(m)) replies.push_back(m);
  return code;
}

std::string message(Json m) {
  m["jsonrpc"] = "2.0";
  return encodeMessage(m);
}

TEST(LspStdio, ASessionEndsWithShutdownAndExit) {
  std::vector<Json> replies;
  int code = runSession(
      message({{"id", 1}, {"method", "initialize"}, {"params", Json::object()}}) +
          message(
              {{"method", "textDocument/didOpen"},
               {"params",
                {{"textDocument",
                  {{"uri", "file:///tmp/x.ctl"}, {"version", 1}, {"text", "material a {}\n"}}}}}}) +
          message({{"id", 2}, {"method", "shutdown"}}) + message({{"method", "exit"}}),
      replies);
  EXPECT_EQ(code, 0);
  ASSERT_EQ(replies.size(), 2u);  // the document's diagnostics were not yet due at the exit
  EXPECT_EQ(replies[0]["id"], 1);
  EXPECT_EQ(replies[1]["id"], 2);
}

TEST(LspStdio, TheEndOfInputWithoutExitIsCodeOne) {
  std::vector<Json> replies;
  EXPECT_EQ(runSession(message({{"id", 1}, {"method", "initialize"}}), replies), 1);
  ASSERT_EQ(replies.size(), 1u);
}

}  // namespace
}  // namespace ctl::lsp
