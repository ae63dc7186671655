#include "lib/store/maintain.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "lib/store/load.h"
#include "lib/store/schema.h"
#include "lib/store/sqlite.h"
#include "lib/store/write.h"

namespace depthcap {
namespace {

Status IntegrityCheck(SqliteConnection& db, std::vector<std::string>* problems) {
  Result<SqliteStatement> check = db.Prepare("PRAGMA integrity_check(20)");
  if (!check.ok()) return check.status();
  for (int i = 0; i < 100; ++i) {
    Result<bool> row = check->Step();
    if (!row.ok()) {
      problems->push_back(row.status().message());
      return Status::Ok();
    }
    if (!*row) break;
    if (check->ColumnText(0) != "ok") problems->push_back("integrity_check: " + check->ColumnText(0));
  }
  return Status::Ok();
}

void CheckContent(const MotionDatabase& db, std::vector<std::string>* problems) {
  for (const Motion& m : db.motions) {
    if (ContentHash(m.frames) != m.content_hash) {
      problems->push_back("motion " + m.name + " (" + m.uuid + "): content hash mismatch");
    }
  }
  const std::string identity = DatabaseIdentity(db.params, db.motions);
  if (identity != db.identity) {
    problems->push_back("identity " + db.identity + " in meta, content gives " + identity);
  }
}

}  // namespace

Result<VerifyReport> VerifyDatabase(const std::string& path) {
  VerifyReport report;
  {
    Result<std::unique_ptr<SqliteConnection>> db = SqliteConnection::Open(path, OpenMode::kReadOnly);
    if (!db.ok()) return db.status();
    Result<int> version = ReadSchemaVersion(**db);
    if (!version.ok()) return version.status();
    DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(path, *version));
    report.schema_version = *version;
    DEPTHCAP_RETURN_IF_ERROR(IntegrityCheck(**db, &report.problems));
  }
  LoadOptions options;
  options.quick_check = false;
  Result<MotionDatabase> loaded = LoadMotionDatabase(path, options);
  if (!loaded.ok()) {
    if (loaded.status().code() == StatusCode::kBusy) return loaded.status();
    report.problems.push_back(loaded.status().message());
    return report;
  }
  report.motions = loaded->motions.size();
  report.frames = loaded->frame_count();
  report.identity = loaded->identity;
  CheckContent(*loaded, &report.problems);
  return report;
}

Status SnapshotDatabase(const std::string& from, const std::string& to) {
  std::error_code ec;
  if (std::filesystem::equivalent(from, to, ec)) return Status::InvalidArgument(to + ": is the source itself");
  Result<std::unique_ptr<SqliteConnection>> source = SqliteConnection::Open(from, OpenMode::kReadOnly);
  if (!source.ok()) return source.status();
  Result<int> version = ReadSchemaVersion(**source);
  if (!version.ok()) return version.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(from, *version));
  const std::string temp = to + ".tmp-" + std::to_string(getpid());
  std::remove(temp.c_str());
  Status copied;
  {
    Result<std::unique_ptr<SqliteConnection>> out = SqliteConnection::Open(temp, OpenMode::kCreate);
    if (!out.ok()) return out.status();
    copied = BackupDatabase(**source, **out);
  }
  if (copied.ok() && std::rename(temp.c_str(), to.c_str()) != 0) {
    copied = Status::IOError(to + ": cannot rename the snapshot into place: " + std::strerror(errno));
  }
  if (!copied.ok()) std::remove(temp.c_str());
  return copied;
}

Result<MergeReport> MergeMotions(const std::string& dst, const DescriptorParams& params,
                                 const std::vector<Motion>& motions) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(dst, ec);
  Result<std::unique_ptr<DatabaseEditor>> editor =
      exists ? DatabaseEditor::Begin(dst) : DatabaseEditor::BeginNew(dst, params);
  if (!editor.ok()) return editor.status();
  if (!((*editor)->params() == params)) {
    return Status::InvalidArgument(dst + ": holds descriptors " + DescriptorParamsId((*editor)->params()) +
                                   ", the motions to add have " + DescriptorParamsId(params));
  }
  Result<std::vector<Motion>> existing = (*editor)->Motions();
  if (!existing.ok()) return existing.status();
  std::map<std::string, const Motion*> by_uuid;
  for (const Motion& m : *existing) by_uuid[m.uuid] = &m;
  MergeReport report;
  for (const Motion& m : motions) {
    const auto it = by_uuid.find(m.uuid);
    if (it != by_uuid.end() && it->second->revision >= m.revision) {
      const bool same = it->second->revision == m.revision && it->second->content_hash == m.content_hash;
      if (!same && it->second->revision == m.revision) report.conflicts.push_back(m.uuid + " (" + m.name + ")");
      ++report.unchanged;
      continue;
    }
    DEPTHCAP_RETURN_IF_ERROR((*editor)->PutMotion(m));
    ++(it == by_uuid.end() ? report.added : report.replaced);
  }
  if (exists && report.added == 0 && report.replaced == 0) return report;  // nothing to write
  DEPTHCAP_RETURN_IF_ERROR((*editor)->Commit());
  return report;
}

Result<MergeReport> MergeDatabases(const std::string& dst, const std::string& src) {
  std::error_code ec;
  if (std::filesystem::equivalent(dst, src, ec)) return Status::InvalidArgument(src + ": is the destination itself");
  LoadOptions options;
  options.verify_hashes = true;
  Result<MotionDatabase> source = LoadMotionDatabase(src, options);
  if (!source.ok()) return source.status();
  return MergeMotions(dst, source->params, source->motions);
}

}  // namespace depthcap
