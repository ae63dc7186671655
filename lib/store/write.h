// Changing a motion database without ever leaving a half-written file.
//
// A DatabaseEditor holds the path's writer lock (write_lock.h) from Begin()/BeginNew()
// until its Commit() has renamed the copy into place, or until it is destroyed without
// one: a second writer of the same path (another editor, merge, import, a snapshot to
// it), in this process or another, is refused at once with Busy ("<path>: another
// program is changing this database; try again when it has finished"), so no update
// is ever lost. Taking the lock removes the copies dead writers left behind.
//
// It works on a private copy, "<path>.tmp-<pid>": Begin() first checks
// the existing file as `depthcap db verify` does (CheckBeforeWrite, verify.h) and
// refuses a damaged one, so no change is ever built on top of damage; then it copies
// the file with SQLite's backup API (a consistent copy even while the daemon reads
// it) and migrates the copy to the current schema. BeginNew() creates an empty one.
// All changes happen in one transaction on the copy. Commit() updates the identity,
// closes and fsyncs the copy and renames it over `path`; readers that have the old
// file open keep reading the old one. Without Commit(), the destructor deletes the copy
// and `path` is exactly as before. Errors name `path`, never the copy.
//
// Thread-safety: one thread per editor.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/store/motion.h"
#include "lib/store/sqlite.h"
#include "lib/store/write_lock.h"

namespace depthcap {

class DatabaseEditor {
 public:
  // NotFound when `path` is missing; Corruption when VerifyDatabase finds a problem
  // (a damaged B-tree, a bad BLOB, a content hash or identity mismatch: the message
  // names the file and the problems); NotSupported/Busy as LoadMotionDatabase; Busy
  // when another writer holds the path's lock; the folder's errors as
  // CheckFolderWritable (write_lock.h).
  static Result<std::unique_ptr<DatabaseEditor>> Begin(const std::string& path);
  // InvalidArgument when `path` already exists or the params are invalid; Busy and
  // the folder's errors as Begin.
  static Result<std::unique_ptr<DatabaseEditor>> BeginNew(const std::string& path, const DescriptorParams& params);
  ~DatabaseEditor();

  const DescriptorParams& params() const { return params_; }
  const std::string& path() const { return path_; }

  // The motions without their frames, in insertion order.
  Result<std::vector<Motion>> Motions();
  // Inserts `m`, replacing a motion with the same UUID. REQUIRES: m.content_hash ==
  // ContentHash(m.frames) (InvalidArgument otherwise) and descriptors of params().
  Status PutMotion(const Motion& m);
  // NotFound when there is no such UUID.
  Status RemoveMotion(const std::string& uuid);

  // Stores the learned joint estimator (lib/forest's model bytes) the motions will be
  // enrolled with, run as `inference` (forest::kOldestInference..kInferenceVersion;
  // another release's motions merged into a new file keep theirs). InvalidArgument
  // naming the file when the bytes do not parse, or when the database already holds
  // motions (their live skeletons were made without this model: a new database takes
  // the model, then the motions are enrolled). Setting the model and inference the
  // database already has changes nothing.
  Status SetJointModel(const std::vector<uint8_t>& bytes, int inference = forest::kInferenceVersion);
  // The joint model stored in the copy (as LoadMotionDatabase reads it); not present
  // when there is none.
  Result<StoredJointModel> JointModel();

  // Makes the changes visible at `path` atomically (see above). The editor is done.
  Status Commit();

 private:
  DatabaseEditor(WriteLock lock, std::string path, std::string temp, std::unique_ptr<SqliteConnection> db,
                 DescriptorParams p);
  Status CheckMotion(const Motion& m) const;
  Status InsertFrames(int64_t motion_id, const Motion& m);

  WriteLock lock_;  // declared first: released after the copy is closed and removed
  std::string path_;
  std::string temp_path_;
  std::unique_ptr<SqliteConnection> db_;
  DescriptorParams params_;
  bool committed_ = false;
};

// BeginNew + Commit: an empty database with these parameters.
Status CreateMotionDatabase(const std::string& path, const DescriptorParams& params);

}  // namespace depthcap
