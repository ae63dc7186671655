#include "lib/store/schema.h"

#include <string>

#include "lib/store/motion.h"
#include "lib/store/schema_sql.h"

namespace depthcap {
namespace {

// kMigrations[i] takes a database from version i + 1 to i + 2.
const char* const kMigrations[] = {
    // 1 -> 2
    "ALTER TABLE motions ADD COLUMN source TEXT NOT NULL DEFAULT '';"
    "ALTER TABLE motions ADD COLUMN revision INTEGER NOT NULL DEFAULT 1;",
    // 2 -> 3
    "ALTER TABLE frames ADD COLUMN live_skeleton BLOB;",
    // 3 -> 4
    "ALTER TABLE frames ADD COLUMN projection BLOB;",
    // 4 -> 5 (the table of schema.sql)
    "CREATE TABLE joint_model (id INTEGER PRIMARY KEY CHECK (id = 1), format TEXT NOT NULL, "
    "sha256 TEXT NOT NULL, bytes BLOB NOT NULL);",
};
static_assert(std::size(kMigrations) == kSchemaVersion - 1, "one migration per version step");

}  // namespace

const char* SchemaSql() { return store_internal::kSchemaSql; }

Status CreateSchema(SqliteConnection& db, const DescriptorParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(db.Exec(SchemaSql(), "cannot create the schema"));
  Result<SqliteStatement> put = db.Prepare("INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  if (!put.ok()) return put.status();
  const std::pair<const char*, std::string> rows[] = {
      {"descriptor_params", DescriptorParamsId(params)},
      {"descriptor_m", std::to_string(params.sample_count)},
      {"descriptor_k", std::to_string(params.coefficients)},
      {"descriptor_both_signs", params.both_signs ? "1" : "0"},
      {"created_at", UtcNowIso8601()},
      {"identity", DatabaseIdentity(params, {})},
  };
  for (const auto& [key, value] : rows) {
    put->BindText(1, key);
    put->BindText(2, value);
    DEPTHCAP_RETURN_IF_ERROR(put->Run("cannot write meta"));
  }
  return Status::Ok();
}

Result<int> ReadSchemaVersion(SqliteConnection& db) {
  Result<int64_t> v = db.QueryInt("PRAGMA user_version");
  if (!v.ok()) return v.status();
  return static_cast<int>(*v);
}

Status CheckSchemaVersion(const std::string& path, int version) {
  if (version > kSchemaVersion) {
    return Status::NotSupported(path + ": schema version " + std::to_string(version) +
                                " is newer than this depthcap supports (" + std::to_string(kSchemaVersion) +
                                "): update depthcap");
  }
  if (version < 1) {
    return Status::NotSupported(path + ": not a depthcap motion database (schema version " + std::to_string(version) +
                                ")");
  }
  return Status::Ok();
}

Status MigrateToCurrent(SqliteConnection& db) {
  Result<int> version = ReadSchemaVersion(db);
  if (!version.ok()) return version.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(db.name(), *version));
  for (int v = *version; v < kSchemaVersion; ++v) {
    const std::string step = "migration " + std::to_string(v) + " -> " + std::to_string(v + 1);
    DEPTHCAP_RETURN_IF_ERROR(db.Exec(kMigrations[v - 1], step));
    DEPTHCAP_RETURN_IF_ERROR(db.Exec("PRAGMA user_version = " + std::to_string(v + 1), step));
  }
  return Status::Ok();
}

}  // namespace depthcap
