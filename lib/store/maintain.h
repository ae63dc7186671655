// Maintenance of motion database files: verify, snapshot, merge. Each names the file
// and the reason on failure and never leaves a half-written file (see write.h).
// Thread-safety: reentrant; each call opens its own connections.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/store/motion.h"

namespace depthcap {

struct VerifyReport {
  int schema_version = 0;
  size_t motions = 0;
  size_t frames = 0;
  std::string identity;               // as stored
  std::vector<std::string> problems;  // empty: the file is sound
};

// PRAGMA integrity_check, then a full load recomputing every content hash and the
// identity. The returned Status is an error only when the file cannot be examined at
// all (missing, locked, not a database, newer schema); damage found is listed in
// problems.
Result<VerifyReport> VerifyDatabase(const std::string& path);

// A consistent copy of `from` at `to` with SQLite's online backup API, correct while
// other programs read `from`. Written to "<to>.tmp-<pid>", flushed, then renamed.
Status SnapshotDatabase(const std::string& from, const std::string& to);

struct MergeReport {
  size_t added = 0;      // UUIDs only in the source
  size_t replaced = 0;   // the source had a newer revision
  size_t unchanged = 0;  // same revision and content, or the destination was newer
  std::vector<std::string> conflicts;  // same revision, other content: destination kept
};

// The union of `dst` and `src` by UUID, written to `dst`; a motion in both takes the
// higher revision. Idempotent: merging the same source again changes nothing (the
// file is not rewritten when nothing changes). InvalidArgument when the descriptor
// parameters differ.
Result<MergeReport> MergeDatabases(const std::string& dst, const std::string& src);

// Adds `motions` to `dst` with the merge rule above, creating `dst` with `params` when
// it does not exist. Used by merge and import.
Result<MergeReport> MergeMotions(const std::string& dst, const DescriptorParams& params,
                                 const std::vector<Motion>& motions);

}  // namespace depthcap
