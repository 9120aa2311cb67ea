// Writing an output file so that it is never damaged: the one module every command's
// output goes through (tables, fmt, plots, frames, pictures, videos, the render manifest).
//
// What `path` names decides how:
//   nothing or a regular file — a temporary beside it (created O_CREAT|O_EXCL under a random
//     name, never through a symlink), written, fsync'd and renamed over it; the temporary is
//     removed on every failure path, so the previous file is intact until the new one is
//     whole. A replaced file keeps its permission bits.
//   a symbolic link — written through: the temporary and the rename happen beside the
//     link's final target, and the link stays.
//   a character device or a FIFO (/dev/null, /dev/stdout, a pipe) — written directly.
//   a directory, a block device or a socket — refused.
// Every call is checked (open, write, fsync, close, rename); a failure names the user's
// path and the OS reason ("cannot write 'ro/f.0001.png': Permission denied"), never the
// temporary's name. ENOSPC says that the previous file is unchanged.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ctl::base {

struct WriteResult {
  bool ok = true;
  std::string error;  // "cannot write 'PATH': REASON"
  explicit operator bool() const { return ok; }
};

// One output file being written. open() prepares it (the temporary, or the device);
// write() appends; commit() puts it in place. Destroyed uncommitted, it removes the
// temporary and leaves the target as it was.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  WriteResult open();
  WriteResult write(std::string_view bytes);
  // The bytes written so far made durable now (fsync), so that commit() has only the
  // rename to do: a writer of many files syncs them side by side, then puts them in place
  // one by one in its own order (runtime/output/render_job.cpp).
  WriteResult sync();
  // With `syncFolder` false the rename is left for the caller to make durable, once for
  // many files, with syncFolder(folder()). The bytes are synced before the rename either
  // way, so the name never holds a short file.
  WriteResult commit(bool syncFolder = true);
  // The folder the temporary is renamed in (a symlink's target's), after open().
  std::filesystem::path folder() const;

  // The descriptor being written (the temporary's, or the device's) after open(): for a
  // writer in another process, which gets it as /dev/fd/N (video.cpp's ffmpeg).
  int fd() const { return fd_; }
  // True when the target is a device or FIFO, written directly (no seeking, no rename).
  bool direct() const { return direct_; }

 private:
  WriteResult fail(int err);
  WriteResult failWith(std::string why);
  void discard();

  std::filesystem::path path_;       // as the user named it: for messages
  std::filesystem::path target_;     // the file that is replaced (a symlink's target)
  std::filesystem::path temporary_;  // empty when writing directly
  int fd_ = -1;
  bool direct_ = false;
  bool existed_ = false;
  bool synced_ = false;  // nothing written since the last sync()
};

// The whole of `bytes` to `path`, as AtomicFile does.
WriteResult writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

// fsync of a folder, so that the renames in it last; a folder that cannot be opened (no
// read permission) is not an error, its files are in place all the same.
WriteResult syncFolder(const std::filesystem::path& dir);

// Removes temporaries that a killed writer left beside `path` (.STEM.tmp-PID-….EXT):
// those whose process is gone. Links are removed, never followed.
void removeStaleTemporaries(const std::filesystem::path& path);

}  // namespace ctl::base
