// Loading a motion database whole into memory: what the daemon does at start and on
// reload (it keeps the old MotionDatabase when this fails).
//
// The file is opened read-only and never written. An older schema is migrated in an
// in-memory copy; a newer one is refused. Errors, each naming the file:
//   NotFound     the file does not exist
//   Busy         another program holds an exclusive lock (waits ~250 ms first)
//   Corruption   not an SQLite file, truncated, quick_check fails, a bad BLOB, a frame
//                count or (with verify_hashes) a content hash that does not match, or
//                (with verify_identity) an identity in meta other than the motions give;
//                a joint model whose bytes do not parse (its check value included) or
//                (with verify_joint_model) do not match its SHA-256
//   NotSupported a schema version newer than kSchemaVersion, a joint model of another
//                format
//   InvalidArgument  descriptor parameters other than `expected`
// Thread-safety: reentrant; each call uses its own connection.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/descriptor/descriptor.h"
#include "lib/store/motion.h"
#include "lib/store/sqlite.h"

namespace depthcap {

struct LoadOptions {
  const DescriptorParams* expected = nullptr;  // when set, other params are refused
  bool verify_hashes = false;                  // recompute every motion's content hash
  bool quick_check = true;                     // PRAGMA quick_check before reading
  bool verify_identity = false;                // recompute the identity (IdentityProblem)
  // Recompute the joint model's SHA-256 (16 MB: about 10^9 instructions, so not
  // implied by verify_hashes, which the daemon's load uses); without it the model's
  // own check value (lib/forest's FNV-1a 64 over its bytes) still catches damage.
  bool verify_joint_model = false;
};

Result<MotionDatabase> LoadMotionDatabase(const std::string& path, const LoadOptions& options = {});

// The descriptor parameters in the meta table; Corruption when missing or
// inconsistent with their id (another descriptor format version).
Result<DescriptorParams> ReadDescriptorParams(SqliteConnection& db);

// The motions (without frames) of an open, current-schema database.
Result<std::vector<Motion>> ReadMotionHeaders(SqliteConnection& db);

// The joint_model table's format of a model whose live skeletons `inference` made
// ("DCFOREST 2 inference 3": lib/forest's magic, kModelVersion and the inference), and
// the hash it stores.
std::string JointModelFormat(int inference = forest::kInferenceVersion);
// The inference of a stored format; NotSupported naming `path` and both formats when
// this depthcap does not run it (another model version, an inference older than
// forest::kOldestInference or newer than kInferenceVersion).
Result<int> JointModelInference(const std::string& format, const std::string& path);
std::string JointModelSha256(const std::vector<uint8_t>& bytes);

// "identity <stored> in meta, content gives <computed>" when db.identity is not
// DatabaseIdentity(db.params, db.motions, db.joint_model.sha256); "" when they agree. The identity covers
// each motion's stored content_hash: check those (verify_hashes) for the whole content.
std::string IdentityProblem(const MotionDatabase& db);

// One value of the meta table, "" when absent.
Result<std::string> ReadMeta(SqliteConnection& db, const std::string& key);

}  // namespace depthcap
