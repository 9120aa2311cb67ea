#include "lsp/stdio_loop.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace ctl::lsp {

namespace {

void writeAll(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the editor has gone: nothing left to tell it
    done += size_t(n);
  }
}

}  // namespace

int serve(int in, int out, const ServerOptions& options) {
  Server server([out](const Json& m) { writeAll(out, encodeMessage(m)); }, options);
  FrameDecoder decoder;
  char buffer[65536];
  while (!server.exited()) {
    int timeout = -1;
    if (auto due = server.nextDeadline()) {
      auto wait =
          std::chrono::duration_cast<std::chrono::milliseconds>(*due - Server::Clock::now());
      timeout = wait.count() > 0 ? int(wait.count()) : 0;
    }
    pollfd p{in, POLLIN, 0};
    int ready = ::poll(&p, 1, timeout);
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      server.publishDue(Server::Clock::now());
      continue;
    }
    ssize_t n = ::read(in, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the editor closed the pipe without `exit`
    decoder.feed(std::string_view(buffer, size_t(n)));
    Json message;
    while (!server.exited() && decoder.next(message)) server.handle(message);
    for (; !decoder.errors().empty(); decoder.errors().pop_front())
      server.badMessage(decoder.errors().front());
    server.publishDue(Server::Clock::now());
  }
  return server.exited() ? server.exitCode() : 1;
}

}  // namespace ctl::lsp
