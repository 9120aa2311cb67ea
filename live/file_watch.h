// Waiting for a save: inotify on the folders of a set of files (`ctl watch`, `ctl preview`).
// The folders are watched, not the files, because editors save by writing a new file and
// renaming it over the old one (a watch on the old inode would see nothing after the first
// save).
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace ctl::live {

class FileWatch {
 public:
  // False from ok() (and `error()` says why) when inotify cannot be had.
  FileWatch();
  ~FileWatch();
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  bool ok() const { return fd_ >= 0 && wake_ >= 0; }
  const std::string& error() const { return error_; }

  // The files to watch from now on (the script, its imports, models, textures); a file
  // that does not exist yet is watched for its creation.
  void watch(const std::vector<std::filesystem::path>& files);

  // Blocks until a watched file is written, replaced, created or removed (true), `timeout`
  // passes or interrupt() is called (false). A burst of events (an editor's write and
  // rename, or a save of several files) within `settle` of each other is one change.
  bool wait(std::chrono::milliseconds timeout,
            std::chrono::milliseconds settle = std::chrono::milliseconds(20));

  // Wakes a wait() from another thread (for shutdown).
  void interrupt();

 private:
  // Reads the pending events; true when one names a watched file.
  bool drain();

  int fd_ = -1, wake_ = -1;
  std::string error_;
  std::map<int, std::filesystem::path> folders_;  // watch descriptor → folder
  std::set<std::filesystem::path> files_;         // absolute, lexically normal
};

}  // namespace ctl::live
