// What every writer of a motion database path does before it writes anything
// (DatabaseEditor, SnapshotDatabase's destination): check the folder, take the path's
// writer lock, and sweep the temporary copies that dead writers left behind.
//
// The lock is flock(LOCK_EX | LOCK_NB) on "<path>.lock" beside the database. That
// file's path never changes when a writer renames its copy over the database, so two
// writers of one path always contend for the same lock. The lock file is removed when
// the lock is released; one left behind by a crash is harmless (the kernel drops the
// lock with the process) and is reused. Readers (the daemon, verify, info, list) take
// no lock. flock locks belong to an open file description: two WriteLocks of one path
// conflict even within one process.
//
// Thread-safety: a WriteLock belongs to one thread at a time; the functions are
// reentrant.
#pragma once

#include <memory>
#include <string>

#include "lib/core/status.h"
#include "lib/store/sqlite.h"

namespace depthcap {

class WriteLock {
 public:
  // An exclusive lock on writing `db_path`, or Busy at once (no waiting) when another
  // writer holds it: "<db_path>: another program is changing this database; try again
  // when it has finished". IOError naming `db_path` and the cause when the lock file
  // cannot be made.
  static Result<WriteLock> Acquire(const std::string& db_path);
  WriteLock(WriteLock&& other) noexcept;
  WriteLock& operator=(WriteLock&& other) noexcept;
  WriteLock(const WriteLock&) = delete;
  WriteLock& operator=(const WriteLock&) = delete;
  ~WriteLock();

  // Removes the lock file and drops the lock; safe to call more than once.
  void Release();
  bool held() const { return fd_ >= 0; }

 private:
  WriteLock(int fd, std::string lock_path) : fd_(fd), lock_path_(std::move(lock_path)) {}
  int fd_ = -1;
  std::string lock_path_;
};

// "<db_path>.tmp-<pid of this process>": where a writer builds its copy.
std::string TempPathFor(const std::string& db_path);

// Deletes `temp` and the SQLite side files it may have (-journal, -wal, -shm).
void RemoveTempFiles(const std::string& temp);

// Ok when new files can be made in `db_path`'s folder. Otherwise, naming `db_path`:
// NotFound "no such folder F", InvalidArgument "F is not a folder", IOError "cannot
// write in folder F: <the system's reason>".
Status CheckFolderWritable(const std::string& db_path);

// A new, empty SQLite file at `temp` (an earlier one and its side files removed
// first): the copy a writer of `db_path` builds; its messages name `db_path`.
Result<std::unique_ptr<SqliteConnection>> OpenTempCopy(const std::string& temp, const std::string& db_path);

// Removes every "<db_path>.tmp-<pid>" (with its -journal, -wal and -shm) whose process
// no longer runs: a copy that an interrupted writer left behind. Copies of running
// processes are left alone. Prints nothing. REQUIRES: the caller holds `db_path`'s
// WriteLock (so a dead pid's copy cannot be in use).
void RemoveStaleTempFiles(const std::string& db_path);

// CheckFolderWritable, WriteLock::Acquire, RemoveStaleTempFiles: the start of every
// write of `db_path`.
Result<WriteLock> BeginWrite(const std::string& db_path);

}  // namespace depthcap
