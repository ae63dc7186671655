#include "lib/store/maintain.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>

#include "lib/forest/model_bytes.h"
#include "lib/store/load.h"
#include "lib/store/schema.h"
#include "lib/store/sqlite.h"
#include "lib/store/write.h"
#include "lib/store/write_lock.h"

namespace depthcap {

Status SnapshotDatabase(const std::string& from, const std::string& to) {
  std::error_code ec;
  if (std::filesystem::equivalent(from, to, ec)) return Status::InvalidArgument(to + ": is the source itself");
  Result<WriteLock> lock = BeginWrite(to);
  if (!lock.ok()) return lock.status();
  Result<std::unique_ptr<SqliteConnection>> source = SqliteConnection::Open(from, OpenMode::kReadOnly);
  if (!source.ok()) return source.status();
  Result<int> version = ReadSchemaVersion(**source);
  if (!version.ok()) return version.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(from, *version));
  const std::string temp = TempPathFor(to);
  Status copied;
  {
    Result<std::unique_ptr<SqliteConnection>> out = OpenTempCopy(temp, to);
    if (!out.ok()) return out.status();
    copied = BackupDatabase(**source, **out);
  }
  if (copied.ok() && std::rename(temp.c_str(), to.c_str()) != 0) {
    copied = Status::IOError(to + ": cannot rename the snapshot into place: " + std::strerror(errno));
  }
  if (!copied.ok()) RemoveTempFiles(temp);
  return copied;
}

namespace {

// One motion per UUID, in first-seen order: the highest revision, the first of equal
// ones. `duplicates` counts the others.
std::vector<const Motion*> OnePerUuid(const std::vector<Motion>& motions, size_t* duplicates) {
  std::vector<const Motion*> out;
  std::map<std::string, size_t> slot_of_uuid;
  for (const Motion& m : motions) {
    const auto [it, inserted] = slot_of_uuid.emplace(m.uuid, out.size());
    if (inserted) {
      out.push_back(&m);
      continue;
    }
    ++*duplicates;
    if (m.revision > out[it->second]->revision) out[it->second] = &m;
  }
  return out;
}

// A joint model's name in messages: its hash's first 16 digits and its inference.
std::string ModelName(const StoredJointModel& model) {
  if (!model.present()) return "none (the morphological skeleton)";
  return model.sha256.substr(0, 16) + " (inference " + std::to_string(model.inference) + ")";
}

// A new destination takes the model; an existing one must already have it.
Status MatchJointModel(DatabaseEditor& editor, bool exists, const StoredJointModel& model) {
  if (!exists) {
    return model.present() ? editor.SetJointModel(forest::SerializeForest(*model.forest), model.inference)
                           : Status::Ok();
  }
  Result<StoredJointModel> held = editor.JointModel();
  if (!held.ok()) return held.status();
  if (held->sha256 == model.sha256 && held->inference == model.inference) return Status::Ok();
  return Status::InvalidArgument(editor.path() + ": its motions were enrolled with joint model " + ModelName(*held) +
                                 ", the motions to add with " + ModelName(model) +
                                 ": their live skeletons do not compare; enroll them again into one database");
}

}  // namespace

Result<MergeReport> MergeMotions(const std::string& dst, const DescriptorParams& params,
                                 const std::vector<Motion>& motions, const StoredJointModel& joint_model) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(dst, ec);
  Result<std::unique_ptr<DatabaseEditor>> editor =
      exists ? DatabaseEditor::Begin(dst) : DatabaseEditor::BeginNew(dst, params);
  if (!editor.ok()) return editor.status();
  if (!((*editor)->params() == params)) {
    return Status::InvalidArgument(dst + ": holds descriptors " + DescriptorParamsId((*editor)->params()) +
                                   ", the motions to add have " + DescriptorParamsId(params));
  }
  DEPTHCAP_RETURN_IF_ERROR(MatchJointModel(**editor, exists, joint_model));
  Result<std::vector<Motion>> existing = (*editor)->Motions();
  if (!existing.ok()) return existing.status();
  std::map<std::string, const Motion*> by_uuid;
  for (const Motion& m : *existing) by_uuid[m.uuid] = &m;
  MergeReport report;
  for (const Motion* m : OnePerUuid(motions, &report.duplicates)) {
    const auto it = by_uuid.find(m->uuid);
    if (it != by_uuid.end() && it->second->revision >= m->revision) {
      const bool conflict = it->second->revision == m->revision && it->second->content_hash != m->content_hash;
      if (conflict)
        report.conflicts.push_back(m->uuid + " (" + m->name + ")");
      else
        ++report.unchanged;
      continue;
    }
    DEPTHCAP_RETURN_IF_ERROR((*editor)->PutMotion(*m));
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
  options.verify_joint_model = true;
  Result<MotionDatabase> source = LoadMotionDatabase(src, options);
  if (!source.ok()) return source.status();
  return MergeMotions(dst, source->params, source->motions, source->joint_model);
}

}  // namespace depthcap
