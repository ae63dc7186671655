// Maintenance of motion database files: verify (verify.h), snapshot, merge. Each names
// the file and the reason on failure and never leaves a half-written file (write.h).
// Thread-safety: reentrant; each call opens its own connections.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/store/motion.h"
#include "lib/store/verify.h"

namespace depthcap {

// A consistent copy of `from` at `to` with SQLite's online backup API, correct while
// other programs read `from`. Holds `to`'s writer lock (write_lock.h: Busy when another
// program is writing `to`); written to "<to>.tmp-<pid>", then renamed. Errors name
// `to`, never the temporary copy.
Status SnapshotDatabase(const std::string& from, const std::string& to);

struct MergeReport {
  size_t added = 0;                    // UUIDs only in the source
  size_t replaced = 0;                 // the source had a newer revision
  size_t unchanged = 0;                // same revision and content, or the destination was newer
  size_t duplicates = 0;               // motions whose UUID came earlier in the same input: merged
                                       // once (the highest revision, the first of equal ones)
  std::vector<std::string> conflicts;  // "<uuid> (<name>)": same revision, other content; the
                                       // destination's is kept; not counted in `unchanged`
};

// The union of `dst` and `src` by UUID, written to `dst`; a motion in both takes the
// higher revision. One of the same revision and other content is a conflict: the
// destination keeps its own, so which one survives depends on the merge's direction;
// the caller must report the conflicts. Idempotent: merging the same source again changes nothing (the
// file is not rewritten when nothing changes). InvalidArgument when the descriptor
// parameters or the joint models (motion.h: StoredJointModel) differ.
Result<MergeReport> MergeDatabases(const std::string& dst, const std::string& src);

// Adds `motions`, enrolled with `joint_model` (not present: the morphological
// skeleton), to `dst` with the merge rule above, creating `dst` with `params` and that
// model when it does not exist. A UUID that occurs more than once in `motions` counts
// once in added/replaced/unchanged and the others in duplicates. InvalidArgument when
// `dst` holds other descriptor parameters or another joint model (its motions' live
// skeletons would not compare with theirs). Used by merge and import.
Result<MergeReport> MergeMotions(const std::string& dst, const DescriptorParams& params,
                                 const std::vector<Motion>& motions, const StoredJointModel& joint_model = {});

}  // namespace depthcap
