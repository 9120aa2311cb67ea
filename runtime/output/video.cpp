#include "runtime/output/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "base/atomic_write.h"
#include "runtime/image/codec.h"
#include "runtime/image/contact_sheet.h"
#include "runtime/image/image_io.h"

extern char** environ;

namespace ctl::runtime {

std::vector<int> playbackOrder(int first, int last, const std::vector<int>& present,
                               const PlaybackSettings& s) {
  std::vector<int> slots;
  if (present.empty() || last < first) return slots;
  std::vector<int> have = present;
  std::sort(have.begin(), have.end());
  int shown = have.front();
  for (int f = first; f <= last; ++f) {
    if (std::binary_search(have.begin(), have.end(), f)) shown = f;
    auto hold = s.holds.find(f);
    const int n = hold != s.holds.end() ? hold->second : s.each;
    for (int i = 0; i < std::max(n, 0); ++i) slots.push_back(shown);
  }
  if (s.reverse) std::reverse(slots.begin(), slots.end());
  return slots;
}

namespace {

// Every slot at the first slot's size.
std::vector<Image> sameSize(const std::vector<const Image*>& slots) {
  std::vector<Image> out;
  const int w = slots.front()->width, h = slots.front()->height;
  for (const Image* im : slots)
    out.push_back(im->width == w && im->height == h ? *im : resizeImage(*im, w, h));
  return out;
}

// The GIF's NETSCAPE2.0 block taken out: with no loop count the GIF plays once.
void removeLoopBlock(std::string& bytes) {
  static const std::string marker = std::string("\x21\xff\x0b", 3) + "NETSCAPE2.0" + "\x03\x01";
  const size_t at = bytes.find(marker);
  if (at == std::string::npos) return;  // nothing to take out
  bytes.erase(at, marker.size() + 3);   // the loop count (2 bytes) and terminator
}

VideoResult failure(std::string message) {
  VideoResult r;
  r.ok = false;
  r.error = std::move(message);
  return r;
}

}  // namespace

VideoResult writeGif(const std::string& path, const std::vector<const Image*>& slots, double fps,
                     bool loop) {
  if (slots.empty()) return failure("no frames to write");
  if (!(fps > 0)) return failure("the frame rate must be positive");
  VideoResult result;
  const int delay = std::max(1, int(100.0 / fps));
  if (std::abs(100.0 / delay - fps) > 1e-6)
    result.notes.push_back(
        fmt::format("GIF delays are whole hundredths of a second: {:g} fps plays at {:g} fps", fps,
                    100.0 / delay));
  const std::vector<Image> frames = sameSize(slots);
  // Encoded in memory, then written by base/atomic_write.
  std::string why;
  const ImageCodec* codec = imageCodec(why);
  if (!codec) return failure(fmt::format("cannot write '{}': {}", path, why));
  std::vector<std::vector<std::uint8_t>> bytesOf;
  bytesOf.reserve(frames.size());
  for (const Image& f : frames) bytesOf.push_back(toSrgb8(f));
  std::optional<std::string> gif =
      codec->encodeGif(frames[0].width, frames[0].height, bytesOf, float(100.0 / delay), loop, why);
  if (!gif) return failure(fmt::format("cannot write '{}': {}", path, why));
  std::string bytes = std::move(*gif);
  if (!loop) removeLoopBlock(bytes);
  if (base::WriteResult w = base::writeFileAtomic(path, bytes); !w) return failure(w.error);
  return result;
}

std::optional<std::string> findProgram(const std::string& name) {
  if (name.find('/') != std::string::npos)
    return access(name.c_str(), X_OK) == 0 ? std::optional<std::string>(name) : std::nullopt;
  if (name.empty()) return std::nullopt;
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find(':', start), path.size());
    // An empty entry means the current folder to a shell: a program planted in the folder
    // of someone else's script would run. It is skipped, and so is any relative entry.
    if (end > start && path[start] == '/') {
      const std::string full = path.substr(start, end - start) + "/" + name;
      if (access(full.c_str(), X_OK) == 0) return full;
    }
    start = end + 1;
  }
  return std::nullopt;
}

VideoResult writeMp4(const std::string& path, const std::vector<const Image*>& slots, double fps,
                     const std::string& ffmpeg) {
  if (slots.empty()) return failure("no frames to write");
  if (!(fps > 0)) return failure("the frame rate must be positive");
  const auto program = findProgram(ffmpeg);
  if (!program)
    return failure(fmt::format(
        "writing an MP4 needs ffmpeg, and '{}' is not on PATH; write a .gif instead, or "
        "install ffmpeg (Debian: apt-get install ffmpeg)",
        ffmpeg));
  const std::vector<Image> frames = sameSize(slots);
  // ffmpeg writes into base/atomic_write's temporary (or the device or FIFO named), given
  // as its descriptor 3: the name of the temporary is never handed out, and an output
  // named "-x" cannot be taken for an option.
  base::AtomicFile file(path);
  if (base::WriteResult w = file.open(); !w) return failure(w.error);
  constexpr int kOutputFd = 3;
  const std::string size = fmt::format("{}x{}", frames[0].width, frames[0].height);
  const std::string rate = fmt::format("{:g}", fps);
  std::vector<std::string> args = {*program,
                                   "-hide_banner",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pix_fmt",
                                   "rgb24",
                                   "-s",
                                   size,
                                   "-framerate",
                                   rate,
                                   "-i",
                                   "-",
                                   "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                   "-c:v",
                                   "libx264",
                                   "-pix_fmt",
                                   "yuv420p",
                                   "-movflags",
                                   "+faststart",
                                   fmt::format("/dev/fd/{}", kOutputFd)};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  int pipefd[2];
  if (pipe(pipefd) != 0) return failure(fmt::format("cannot start ffmpeg: {}", strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipefd[0], 0);
  posix_spawn_file_actions_addclose(&actions, pipefd[1]);
  posix_spawn_file_actions_addclose(&actions, pipefd[0]);
  posix_spawn_file_actions_adddup2(&actions, file.fd(), kOutputFd);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program->c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipefd[0]);
  if (rc != 0) {
    close(pipefd[1]);
    return failure(fmt::format("cannot start '{}': {}", *program, strerror(rc)));
  }
  // ffmpeg may stop reading early (a bad argument): a write error, not a SIGPIPE death.
  struct sigaction ignore {
  }, previous{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &previous);
  bool wrote = true;
  for (const Image& f : frames) {
    const std::vector<std::uint8_t> bytes = toSrgb8(f);
    size_t done = 0;
    while (wrote && done < bytes.size()) {
      const ssize_t n = write(pipefd[1], bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        wrote = false;
      else
        done += size_t(n);
    }
    if (!wrote) break;
  }
  close(pipefd[1]);
  sigaction(SIGPIPE, &previous, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!wrote || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return failure(fmt::format("ffmpeg failed writing '{}' (exit status {})", path,
                               WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  if (base::WriteResult w = file.commit(); !w) return failure(w.error);
  return {};
}

}  // namespace ctl::runtime
