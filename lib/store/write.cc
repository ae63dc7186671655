#include "lib/store/write.h"

#include <unistd.h>

#include <fcntl.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "lib/forest/model_bytes.h"
#include "lib/store/codec.h"
#include "lib/store/load.h"
#include "lib/store/schema.h"
#include "lib/store/verify.h"
#include "lib/store/write_lock.h"

namespace depthcap {
namespace {

// Flushes the closed copy `temp` of `path` to disk (the rename must not overtake its
// contents); errors name `path`.
Status SyncFile(const std::string& temp, const std::string& path) {
  const int fd = ::open(temp.c_str(), O_RDONLY);
  if (fd < 0) return Status::IOError(path + ": cannot reopen the new copy to flush it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) return Status::IOError(path + ": cannot flush the new copy to disk: " + std::strerror(err));
  return Status::Ok();
}

// The joint_model row's hash and format, both "" when there is none.
struct JointModelRow {
  std::string sha256, format;
};

Result<JointModelRow> StoredJointModelRow(SqliteConnection& db) {
  Result<SqliteStatement> q = db.Prepare("SELECT sha256, format FROM joint_model WHERE id = 1");
  if (!q.ok()) return q.status();
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  if (!*row) return JointModelRow{};
  return JointModelRow{q->ColumnText(0), q->ColumnText(1)};
}

Status UpdateIdentity(SqliteConnection& db, const DescriptorParams& params) {
  Result<std::vector<Motion>> motions = ReadMotionHeaders(db);
  if (!motions.ok()) return motions.status();
  Result<JointModelRow> model = StoredJointModelRow(db);
  if (!model.ok()) return model.status();
  Result<SqliteStatement> put = db.Prepare("INSERT OR REPLACE INTO meta(key, value) VALUES('identity', ?)");
  if (!put.ok()) return put.status();
  put->BindText(1, DatabaseIdentity(params, *motions, model->sha256));
  return put->Run("cannot write the identity");
}

}  // namespace

DatabaseEditor::DatabaseEditor(WriteLock lock, std::string path, std::string temp, std::unique_ptr<SqliteConnection> db,
                               DescriptorParams p)
    : lock_(std::move(lock)), path_(std::move(path)), temp_path_(std::move(temp)), db_(std::move(db)), params_(p) {}

DatabaseEditor::~DatabaseEditor() {
  if (committed_) return;
  db_.reset();
  RemoveTempFiles(temp_path_);
}  // lock_ is released after the copy is gone

Result<std::unique_ptr<DatabaseEditor>> DatabaseEditor::Begin(const std::string& path) {
  Result<WriteLock> lock = BeginWrite(path);
  if (!lock.ok()) return lock.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckBeforeWrite(path));
  Result<std::unique_ptr<SqliteConnection>> source = SqliteConnection::Open(path, OpenMode::kReadOnly);
  if (!source.ok()) return source.status();
  Result<int> version = ReadSchemaVersion(**source);
  if (!version.ok()) return version.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(path, *version));
  const std::string temp = TempPathFor(path);
  Result<std::unique_ptr<SqliteConnection>> copy = OpenTempCopy(temp, path);
  if (!copy.ok()) return copy.status();
  std::unique_ptr<DatabaseEditor> editor(new DatabaseEditor(std::move(*lock), path, temp, std::move(*copy), {}));
  DEPTHCAP_RETURN_IF_ERROR(BackupDatabase(**source, *editor->db_));
  source->reset();
  DEPTHCAP_RETURN_IF_ERROR(editor->db_->Exec("PRAGMA foreign_keys = ON; BEGIN IMMEDIATE", "cannot start editing"));
  DEPTHCAP_RETURN_IF_ERROR(MigrateToCurrent(*editor->db_));
  Result<DescriptorParams> params = ReadDescriptorParams(*editor->db_);
  if (!params.ok()) return params.status().WithContext(path);
  editor->params_ = *params;
  return editor;
}

Result<std::unique_ptr<DatabaseEditor>> DatabaseEditor::BeginNew(const std::string& path,
                                                                 const DescriptorParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateDescriptorParams(params).WithContext(path));
  Result<WriteLock> lock = BeginWrite(path);
  if (!lock.ok()) return lock.status();
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return Status::InvalidArgument(path + ": already exists");
  const std::string temp = TempPathFor(path);
  Result<std::unique_ptr<SqliteConnection>> db = OpenTempCopy(temp, path);
  if (!db.ok()) return db.status();
  std::unique_ptr<DatabaseEditor> editor(new DatabaseEditor(std::move(*lock), path, temp, std::move(*db), params));
  DEPTHCAP_RETURN_IF_ERROR(editor->db_->Exec("PRAGMA foreign_keys = ON; BEGIN IMMEDIATE", "cannot start editing"));
  DEPTHCAP_RETURN_IF_ERROR(CreateSchema(*editor->db_, params));
  return editor;
}

Result<std::vector<Motion>> DatabaseEditor::Motions() { return ReadMotionHeaders(*db_); }

Status DatabaseEditor::CheckMotion(const Motion& m) const {
  const std::string where = path_ + ": motion " + m.name;
  if (m.uuid.size() != 36) return Status::InvalidArgument(where + ": bad UUID '" + m.uuid + "'");
  if (ContentHash(m.frames) != m.content_hash) return Status::InvalidArgument(where + ": content hash mismatch");
  for (const MotionFrame& f : m.frames) {
    if (f.descriptor.values.size() != static_cast<size_t>(params_.coefficients)) {
      return Status::InvalidArgument(where + ": descriptor of " + std::to_string(f.descriptor.values.size()) +
                                     " values, the database holds " + DescriptorParamsId(params_));
    }
    if (!f.projection.empty() && f.projection.size() != kProjectionValues) {
      return Status::InvalidArgument(where + ": frame " + std::to_string(f.frame_index) + ": projection of " +
                                     std::to_string(f.projection.size()) + " values, not " +
                                     std::to_string(kProjectionValues));
    }
  }
  return Status::Ok();
}

Status DatabaseEditor::PutMotion(const Motion& m) {
  DEPTHCAP_RETURN_IF_ERROR(CheckMotion(m));
  Result<SqliteStatement> del = db_->Prepare("DELETE FROM motions WHERE uuid = ?");
  if (!del.ok()) return del.status();
  del->BindText(1, m.uuid);
  DEPTHCAP_RETURN_IF_ERROR(del->Run("cannot replace motion " + m.uuid));
  Result<SqliteStatement> ins = db_->Prepare(
      "INSERT INTO motions(uuid, name, action, source, fps, frame_count, revision, created_at, content_hash) "
      "VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!ins.ok()) return ins.status();
  ins->BindText(1, m.uuid);
  ins->BindText(2, m.name);
  ins->BindText(3, m.action);
  ins->BindText(4, m.source);
  ins->BindDouble(5, m.fps);
  ins->BindInt(6, static_cast<int64_t>(m.frames.size()));
  ins->BindInt(7, m.revision);
  ins->BindText(8, m.created_at);
  ins->BindText(9, m.content_hash);
  DEPTHCAP_RETURN_IF_ERROR(ins->Run("cannot insert motion " + m.name));
  Result<int64_t> id = db_->QueryInt("SELECT last_insert_rowid()");
  if (!id.ok()) return id.status();
  return InsertFrames(*id, m);
}

Status DatabaseEditor::InsertFrames(int64_t motion_id, const Motion& m) {
  Result<SqliteStatement> ins = db_->Prepare(
      "INSERT INTO frames(motion_id, frame_index, descriptor, skeleton, pixel_count, min_u, min_v, max_u, "
      "max_v, centroid_u, centroid_v, median_depth_mm, centroid_x_mm, centroid_y_mm, centroid_z_mm, live_skeleton, "
      "projection) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!ins.ok()) return ins.status();
  for (const MotionFrame& f : m.frames) {
    const StoredPersonStats& s = f.stats;
    ins->BindInt(1, motion_id);
    ins->BindInt(2, f.frame_index);
    ins->BindBlob(3, EncodeDescriptor(f.descriptor));
    ins->BindBlob(4, EncodeSkeleton(f.skeleton));
    ins->BindInt(5, s.pixel_count);
    ins->BindInt(6, s.min_u);
    ins->BindInt(7, s.min_v);
    ins->BindInt(8, s.max_u);
    ins->BindInt(9, s.max_v);
    ins->BindDouble(10, s.centroid_px.u);
    ins->BindDouble(11, s.centroid_px.v);
    ins->BindInt(12, s.median_depth_mm);
    ins->BindDouble(13, s.centroid_mm.x);
    ins->BindDouble(14, s.centroid_mm.y);
    ins->BindDouble(15, s.centroid_mm.z);
    if (f.has_live)
      ins->BindBlob(16, EncodeSkeleton(f.live));
    else
      ins->BindNull(16);
    if (!f.projection.empty())
      ins->BindBlob(17, EncodeProjection(f.projection));
    else
      ins->BindNull(17);
    DEPTHCAP_RETURN_IF_ERROR(ins->Run("cannot insert frame " + std::to_string(f.frame_index) + " of " + m.name));
  }
  return Status::Ok();
}

Status DatabaseEditor::RemoveMotion(const std::string& uuid) {
  Result<SqliteStatement> del = db_->Prepare("DELETE FROM motions WHERE uuid = ?");
  if (!del.ok()) return del.status();
  del->BindText(1, uuid);
  DEPTHCAP_RETURN_IF_ERROR(del->Run("cannot remove motion " + uuid));
  Result<int64_t> changed = db_->QueryInt("SELECT changes()");
  if (!changed.ok()) return changed.status();
  if (*changed == 0) return Status::NotFound(path_ + ": no motion " + uuid);
  return Status::Ok();
}

Status DatabaseEditor::SetJointModel(const std::vector<uint8_t>& bytes, int inference) {
  Result<forest::Forest> parsed = forest::ParseForest(bytes);
  if (!parsed.ok()) return Status::InvalidArgument(path_ + ": not a joint model: " + parsed.status().message());
  const std::string sha = JointModelSha256(bytes), format = JointModelFormat(inference);
  Result<JointModelRow> current = StoredJointModelRow(*db_);
  if (!current.ok()) return current.status();
  if (current->sha256 == sha && current->format == format) return Status::Ok();
  Result<int64_t> motions = db_->QueryInt("SELECT count(*) FROM motions");
  if (!motions.ok()) return motions.status();
  if (*motions > 0) {
    return Status::InvalidArgument(path_ + ": holds " + std::to_string(*motions) +
                                   " motions enrolled without this joint model; create a new database with "
                                   "the model (db create --joint-model) and enroll the motions into it");
  }
  Result<SqliteStatement> put =
      db_->Prepare("INSERT OR REPLACE INTO joint_model(id, format, sha256, bytes) VALUES(1, ?, ?, ?)");
  if (!put.ok()) return put.status();
  put->BindText(1, format);
  put->BindText(2, sha);
  put->BindBlob(3, bytes);
  return put->Run("cannot store the joint model");
}

Result<StoredJointModel> DatabaseEditor::JointModel() {
  Result<SqliteStatement> q = db_->Prepare("SELECT bytes, sha256, format FROM joint_model WHERE id = 1");
  if (!q.ok()) return q.status();
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  StoredJointModel out;
  if (!*row) return out;
  Result<int> inference = JointModelInference(q->ColumnText(2), path_);
  if (!inference.ok()) return inference.status();
  out.inference = *inference;
  const std::vector<uint8_t> bytes = q->ColumnBlob(0);
  Result<forest::Forest> parsed = forest::ParseForest(bytes);
  if (!parsed.ok()) return Status::Corruption(path_ + ": joint model: " + parsed.status().message());
  out.forest = std::make_shared<const forest::Forest>(std::move(*parsed));
  out.sha256 = q->ColumnText(1);
  out.bytes = bytes.size();
  return out;
}

Status DatabaseEditor::Commit() {
  DEPTHCAP_RETURN_IF_ERROR(UpdateIdentity(*db_, params_));
  DEPTHCAP_RETURN_IF_ERROR(db_->Exec("COMMIT", "cannot commit"));
  db_.reset();
  DEPTHCAP_RETURN_IF_ERROR(SyncFile(temp_path_, path_));
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    return Status::IOError(path_ + ": cannot rename the new database into place: " + std::strerror(errno));
  }
  committed_ = true;
  lock_.Release();
  return Status::Ok();
}

Status CreateMotionDatabase(const std::string& path, const DescriptorParams& params) {
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::BeginNew(path, params);
  if (!editor.ok()) return editor.status();
  return (*editor)->Commit();
}

}  // namespace depthcap
