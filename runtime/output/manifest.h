// The manifest beside rendered frames (DIR/.ctl-manifest): which frame each file holds, the
// content hash it was rendered from and the hash of its bytes as written (docs/render.md).
//
// It is an append-only log, so recording a frame costs O(1) however long the film: one line
// per recorded frame, appended and fsync'd under an fcntl lock, the last line for a file
// winning. fcntl locks are the ones NFS honours (through lockd, or NFSv4's own), so many
// tasks on many nodes may record into one shared folder at once. Reading compacts the log
// when more than half its lines are superseded.
//
// The format is the one earlier versions wrote whole (the header, then one line per
// file), read the same way (a later line for a file replaces an earlier one), so a folder
// rendered by an earlier `ctl` reads unchanged, and an earlier `ctl` reads a log.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace ctl::runtime {

// The log, and the lock file beside it (never replaced, so every writer locks one inode).
inline constexpr const char* kManifestName = ".ctl-manifest";
inline constexpr const char* kManifestLockName = ".ctl-manifest.lock";
inline constexpr const char* kManifestHeader = "ctl-manifest 1";

// One line: FRAME HASH FILE_HASH FILE. HASH is the frame's content hash (frameHash),
// FILE_HASH the hash of the file's bytes as written (fileHash), both 32 hex digits; FILE
// the file's name in DIR (it may hold spaces: it is the rest of the line).
struct ManifestEntry {
  int frame = 0;
  std::string hash, fileHash, file;
  bool operator==(const ManifestEntry&) const = default;
};

using Manifest = std::map<std::string, ManifestEntry>;  // by file name

// The entries, the last line for each file winning; empty when there is no manifest (or
// its header is not ours). A last line without its newline (a writer killed mid-line) is
// not read. When more than half the lines are superseded the log is rewritten compacted,
// under the lock, if the folder is writable (a read-only folder is only read).
Manifest readManifest(const std::filesystem::path& dir);

// Appends the entry's line and fsyncs it, under an exclusive fcntl lock on the lock file;
// the header first when the log is new. False and `error` when it cannot lock or write.
// With `sync` false the line is not fsync'd: a crash may lose it (the frame is rendered
// again; never skipped wrongly, since a skip re-hashes the file). The fsync is the disk's
// latency (about 5 ms on the development machine), the rest a few microseconds.
bool recordFrame(const std::filesystem::path& dir, const ManifestEntry& entry, std::string& error,
                 bool sync = true);

// fsyncs the log: what recordFrame with `sync` false leaves for later, once for many
// lines. False and `error` when the log cannot be opened or synced.
bool syncManifest(const std::filesystem::path& dir, std::string& error);

// The line for an entry, without its newline.
std::string manifestLine(const ManifestEntry& entry);

}  // namespace ctl::runtime
