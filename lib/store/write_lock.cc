#include "lib/store/write_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace depthcap {
namespace {

constexpr const char* kSideFiles[] = {"", "-journal", "-wal", "-shm"};

std::string FolderOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

Status CannotWriteIn(const std::string& db_path, int err) {
  return Status::IOError(db_path + ": cannot write in folder " + FolderOf(db_path) + ": " + std::strerror(err));
}

Status Busy(const std::string& db_path) {
  return Status::Busy(db_path + ": another program is changing this database; try again when it has finished");
}

// True when `fd` is still the file at `path` (a releasing holder removes the lock
// file: a lock on the removed file guards nothing).
bool IsFileAt(int fd, const std::string& path) {
  struct stat by_fd = {};
  struct stat by_path = {};
  if (::fstat(fd, &by_fd) != 0 || ::stat(path.c_str(), &by_path) != 0) return false;
  return by_fd.st_dev == by_path.st_dev && by_fd.st_ino == by_path.st_ino;
}

// The pid in "<base>.tmp-<pid>[-journal|-wal|-shm]", or 0 when `name` is not such a name.
pid_t TempFilePid(const std::string& name, const std::string& base) {
  const std::string prefix = base + ".tmp-";
  if (name.compare(0, prefix.size(), prefix) != 0) return 0;
  size_t end = prefix.size();
  long long pid = 0;
  while (end < name.size() && name[end] >= '0' && name[end] <= '9' && pid < (1LL << 31)) {
    pid = pid * 10 + (name[end++] - '0');
  }
  if (end == prefix.size() || pid <= 0 || pid >= (1LL << 31)) return 0;
  const std::string suffix = name.substr(end);
  for (const char* side : kSideFiles) {
    if (suffix == side) return static_cast<pid_t>(pid);
  }
  return 0;
}

bool ProcessIsGone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

}  // namespace

Result<WriteLock> WriteLock::Acquire(const std::string& db_path) {
  const std::string lock_path = db_path + ".lock";
  for (int attempt = 0; attempt < 10; ++attempt) {
    const int fd = ::open(lock_path.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) return CannotWriteIn(db_path, errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd);
      if (err == EWOULDBLOCK) return Busy(db_path);
      return Status::IOError(db_path + ": cannot lock " + lock_path + ": " + std::strerror(err));
    }
    if (IsFileAt(fd, lock_path)) return WriteLock(fd, lock_path);
    ::close(fd);  // its holder removed it as it finished: lock the next one
  }
  return Busy(db_path);
}

WriteLock::WriteLock(WriteLock&& other) noexcept : fd_(other.fd_), lock_path_(std::move(other.lock_path_)) {
  other.fd_ = -1;
}

WriteLock& WriteLock::operator=(WriteLock&& other) noexcept {
  if (this != &other) {
    Release();
    fd_ = other.fd_;
    lock_path_ = std::move(other.lock_path_);
    other.fd_ = -1;
  }
  return *this;
}

WriteLock::~WriteLock() { Release(); }

void WriteLock::Release() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());  // before the unlock, so a waiting writer sees it gone
  ::close(fd_);
  fd_ = -1;
}

std::string TempPathFor(const std::string& db_path) { return db_path + ".tmp-" + std::to_string(::getpid()); }

void RemoveTempFiles(const std::string& temp) {
  for (const char* side : kSideFiles) std::remove((temp + side).c_str());
}

Result<std::unique_ptr<SqliteConnection>> OpenTempCopy(const std::string& temp, const std::string& db_path) {
  RemoveTempFiles(temp);
  return SqliteConnection::Open(temp, OpenMode::kCreate, 250, db_path);
}

Status CheckFolderWritable(const std::string& db_path) {
  const std::string folder = FolderOf(db_path);
  struct stat st = {};
  if (::stat(folder.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT || err == ENOTDIR) return Status::NotFound(db_path + ": no such folder " + folder);
    return CannotWriteIn(db_path, err);
  }
  if (!S_ISDIR(st.st_mode)) return Status::InvalidArgument(db_path + ": " + folder + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) return CannotWriteIn(db_path, errno);
  return Status::Ok();
}

void RemoveStaleTempFiles(const std::string& db_path) {
  const std::string base = std::filesystem::path(db_path).filename().string();
  std::error_code ec;
  for (std::filesystem::directory_iterator it(FolderOf(db_path), ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t pid = TempFilePid(it->path().filename().string(), base);
    std::error_code ignored;  // a file that cannot be removed stays; the write goes on
    if (pid != 0 && pid != ::getpid() && ProcessIsGone(pid)) std::filesystem::remove(it->path(), ignored);
  }
}

Result<WriteLock> BeginWrite(const std::string& db_path) {
  DEPTHCAP_RETURN_IF_ERROR(CheckFolderWritable(db_path));
  Result<WriteLock> lock = WriteLock::Acquire(db_path);
  if (!lock.ok()) return lock.status();
  RemoveStaleTempFiles(db_path);
  return lock;
}

}  // namespace depthcap
