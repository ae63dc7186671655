// Files written so that a reader sees either the old file or the whole new one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

// A new version of the file at `path()`, written under a temporary name beside it
// (same directory, so the final rename stays on one file system) by anything that
// takes a path, e.g. a library that opens the file itself. Commit() flushes the
// temporary file to disk and renames it over `path()`; until then `path()` is exactly
// as before. Destroyed without a successful Commit(), it removes the temporary file.
// Thread-safety: one thread per object.
class PendingFile {
 public:
  // The temporary file is "<file>.tmp-<pid><suffix>" (a suffix such as ".oni" for
  // programs that go by the extension); it is not created here. <file> is `path`, or,
  // when `path` is a symbolic link, the file it points to: the link is kept and its
  // target replaced. InvalidArgument when `path` is a directory or another
  // non-regular file (a device, a FIFO, a socket: never removed or replaced); IOError
  // when the folder that should hold the file does not exist. Errors name `path`.
  static Result<PendingFile> Begin(const std::string& path, const std::string& suffix = "");
  PendingFile(PendingFile&& other) noexcept;
  PendingFile& operator=(PendingFile&&) = delete;
  PendingFile(const PendingFile&) = delete;
  ~PendingFile();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_path_; }

  // IOError naming path() when the temporary file is missing, cannot be flushed or
  // renamed (then it is removed). After success the object owns nothing.
  Status Commit();

 private:
  PendingFile(std::string path, std::string target, std::string temp)
      : path_(std::move(path)), target_(std::move(target)), temp_path_(std::move(temp)) {}
  std::string path_;
  std::string target_;     // the file the rename replaces: path_, or its link's target
  std::string temp_path_;  // empty once committed or moved from
};

// Writes `bytes` through a PendingFile: "<path>.tmp-<pid>", flushed to disk, renamed
// over `path` (over its target when `path` is a symbolic link). On failure the
// temporary file is removed, `path` is untouched, and the Status names the path and the
// OS's reason (IOError; InvalidArgument for a directory or another non-regular file).
Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace depthcap
