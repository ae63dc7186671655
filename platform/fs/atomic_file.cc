#include "platform/fs/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace depthcap {
namespace {

// Flushes a written, closed file to disk, so that the rename cannot overtake its data.
int SyncToDisk(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0) return errno;
  const int err = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  return err;
}

// What an existing non-regular file is, for the error that refuses to replace it.
const char* KindOf(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory: return "a directory";
    case std::filesystem::file_type::character:
    case std::filesystem::file_type::block: return "a device";
    case std::filesystem::file_type::fifo: return "a FIFO";
    case std::filesystem::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}

// The file `path` names once its symbolic links are followed (the last one may point
// at a file that does not exist yet); `path` itself when it is no link.
Result<std::filesystem::path> FollowLinks(const std::string& path) {
  namespace fs = std::filesystem;
  constexpr int kMaxLinks = 40;  // as the kernel's own limit on a path's links
  fs::path at = path;
  for (int hops = 0; hops < kMaxLinks; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(at, ec))) return at;
    const fs::path next = fs::read_symlink(at, ec);
    if (ec) return Status::IOError(path + ": cannot follow the symbolic link: " + ec.message());
    at = next.is_absolute() ? next : at.parent_path() / next;
  }
  return Status::InvalidArgument(path + ": too many levels of symbolic links");
}

}  // namespace

Result<PendingFile> PendingFile::Begin(const std::string& path, const std::string& suffix) {
  namespace fs = std::filesystem;
  std::error_code ec;
  Result<std::filesystem::path> followed = FollowLinks(path);
  if (!followed.ok()) return followed.status();
  const fs::path& target = *followed;
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    return Status::InvalidArgument(path + ": is " + KindOf(status.type()) +
                                   ", which is never replaced; give the path of a regular file to write");
  }
  const fs::path folder = target.parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec)) {
    return Status::IOError(path + ": cannot create: no such folder " + folder.string());
  }
  return PendingFile(path, target.string(), target.string() + ".tmp-" + std::to_string(::getpid()) + suffix);
}

PendingFile::PendingFile(PendingFile&& other) noexcept
    : path_(std::move(other.path_)), target_(std::move(other.target_)), temp_path_(std::move(other.temp_path_)) {
  other.temp_path_.clear();
}

PendingFile::~PendingFile() {
  if (!temp_path_.empty()) std::remove(temp_path_.c_str());
}

Status PendingFile::Commit() {
  if (temp_path_.empty()) return Status::IOError(path_ + ": nothing to commit");
  if (const int err = SyncToDisk(temp_path_); err != 0) {
    return Status::IOError(path_ + ": cannot flush the new file to disk: " + std::strerror(err));
  }
  if (std::rename(temp_path_.c_str(), target_.c_str()) != 0) {
    return Status::IOError(path_ + ": cannot rename the new file into place: " + std::strerror(errno));
  }
  temp_path_.clear();
  return Status::Ok();
}

Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  Result<PendingFile> pending = PendingFile::Begin(path);
  if (!pending.ok()) return pending.status();
  std::FILE* f = std::fopen(pending->temp_path().c_str(), "wb");
  if (f == nullptr) return Status::IOError(path + ": cannot create: " + std::strerror(errno));
  int err = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size() || std::fflush(f) != 0) err = errno;
  if (std::fclose(f) != 0 && err == 0) err = errno;
  if (err != 0) return Status::IOError(path + ": write failed: " + std::strerror(err));
  return pending->Commit();
}

}  // namespace depthcap
