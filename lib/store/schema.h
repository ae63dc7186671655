// The schema of the motion database (schema.sql), its version and its migrations.
//
// The version is PRAGMA user_version. Migration i takes a file from version i to i+1;
// MigrateToCurrent() applies them in order inside the caller's transaction. A file of
// a newer version than kSchemaVersion is refused (NotSupported), never guessed at.
// History:
//   1  meta, motions (uuid, name, action, fps, frame_count, created_at, content_hash),
//      frames
//   2  motions gain source and revision (merge: the newer revision wins)
//   3  frames gain live_skeleton (the morphological skeleton at enrollment, or NULL)
//   4  frames gain projection (side/top projection descriptors at enrollment, or NULL)
//   5  joint_model (the learned joint estimator the live skeletons are made with)
#pragma once

#include "lib/core/status.h"
#include "lib/descriptor/descriptor.h"
#include "lib/store/sqlite.h"

namespace depthcap {

inline constexpr int kSchemaVersion = 5;

// The text of schema.sql (the newest schema).
const char* SchemaSql();

// Creates the tables of an empty database and its meta rows (params, created_at).
Status CreateSchema(SqliteConnection& db, const DescriptorParams& params);

// PRAGMA user_version. Corruption when the file is not a database.
Result<int> ReadSchemaVersion(SqliteConnection& db);

// Takes the database from its version to kSchemaVersion. NotSupported for a newer or
// a zero (not a depthcap database) version.
Status MigrateToCurrent(SqliteConnection& db);

// NotSupported naming the file unless 1 <= version <= kSchemaVersion.
Status CheckSchemaVersion(const std::string& path, int version);

}  // namespace depthcap
