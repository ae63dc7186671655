#include "lib/store/load.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>

#include "lib/forest/estimate.h"
#include "lib/forest/model_bytes.h"
#include "lib/store/codec.h"
#include "lib/store/schema.h"
#include "lib/store/sha256.h"

namespace depthcap {
namespace {

Status QuickCheck(SqliteConnection& db) {
  Result<SqliteStatement> check = db.Prepare("PRAGMA quick_check");
  if (!check.ok()) return check.status();
  Result<bool> row = check->Step();
  if (!row.ok()) return row.status();
  const std::string verdict = *row ? check->ColumnText(0) : "no answer";
  if (verdict != "ok") return Status::Corruption(db.name() + ": damaged database: " + verdict);
  return Status::Ok();
}

// An older schema: a migrated copy in memory (the file itself stays untouched).
Result<std::unique_ptr<SqliteConnection>> MigratedInMemory(SqliteConnection& file) {
  Result<std::unique_ptr<SqliteConnection>> mem = SqliteConnection::Open(":memory:", OpenMode::kCreate);
  if (!mem.ok()) return mem.status();
  DEPTHCAP_RETURN_IF_ERROR(BackupDatabase(file, **mem));
  DEPTHCAP_RETURN_IF_ERROR(MigrateToCurrent(**mem).WithContext(file.name()));
  return mem;
}

// What is wrong with a frame row ("" = nothing): a BLOB that failed to decode, or a
// descriptor that is not `coefficients` long.
std::string DecodeFrame(const SqliteStatement& row, size_t coefficients, MotionFrame* f) {
  f->frame_index = static_cast<uint32_t>(row.ColumnInt(1));
  if (!DecodeDescriptor(row.ColumnBlobView(2), &f->descriptor)) return "bad descriptor BLOB";
  if (!DecodeSkeleton(row.ColumnBlobView(3), &f->skeleton)) return "bad skeleton BLOB";
  StoredPersonStats& s = f->stats;
  s.pixel_count = static_cast<uint32_t>(row.ColumnInt(4));
  s.min_u = static_cast<int32_t>(row.ColumnInt(5));
  s.min_v = static_cast<int32_t>(row.ColumnInt(6));
  s.max_u = static_cast<int32_t>(row.ColumnInt(7));
  s.max_v = static_cast<int32_t>(row.ColumnInt(8));
  s.centroid_px = {static_cast<float>(row.ColumnDouble(9)), static_cast<float>(row.ColumnDouble(10))};
  s.median_depth_mm = static_cast<uint16_t>(row.ColumnInt(11));
  s.centroid_mm = {static_cast<float>(row.ColumnDouble(12)), static_cast<float>(row.ColumnDouble(13)),
                   static_cast<float>(row.ColumnDouble(14))};
  const ByteSpan live = row.ColumnBlobView(15);
  f->has_live = !live.empty();
  if (f->has_live && !DecodeSkeleton(live, &f->live)) return "bad live_skeleton BLOB";
  if (row.ColumnIsNull(16)) {
    f->projection.clear();
  } else if (!DecodeProjection(row.ColumnBlobView(16), &f->projection)) {
    return "bad projection BLOB (" + std::to_string(row.ColumnBlobView(16).size()) + " bytes, not " +
           std::to_string(kProjectionBlobBytes) + ")";
  }
  if (f->descriptor.values.size() != coefficients) return "descriptor of the wrong length";
  return "";
}

// A motion's frames are reserved as declared, up to this many (a damaged count must not
// allocate much: CheckMotions then refuses it).
constexpr size_t kMaxReservedFrames = 1 << 16;

// The frames, in (motion, frame_index) order, each appended to its motion; a message
// names the frame (built only on failure).
Status ReadFrames(SqliteConnection& db, const std::map<int64_t, size_t>& index_of_id,
                  const std::vector<size_t>& declared, MotionDatabase* out) {
  Result<SqliteStatement> q = db.Prepare(
      "SELECT motion_id, frame_index, descriptor, skeleton, pixel_count, min_u, min_v, max_u, max_v, "
      "centroid_u, centroid_v, median_depth_mm, centroid_x_mm, centroid_y_mm, centroid_z_mm, live_skeleton, "
      "projection FROM frames ORDER BY motion_id, frame_index");
  if (!q.ok()) return q.status();
  for (size_t i = 0; i < out->motions.size() && i < declared.size(); ++i) {
    out->motions[i].frames.reserve(std::min(declared[i], kMaxReservedFrames));
  }
  const size_t k = static_cast<size_t>(out->params.coefficients);
  int64_t last_id = 0;
  Motion* m = nullptr;
  for (;;) {
    Result<bool> row = q->Step();
    if (!row.ok()) return row.status();
    if (!*row) return Status::Ok();
    if (const int64_t id = q->ColumnInt(0); m == nullptr || id != last_id) {
      const auto it = index_of_id.find(id);
      if (it == index_of_id.end()) return Status::Corruption(db.name() + ": a frame of no motion");
      m = &out->motions[it->second];
      last_id = id;
    }
    MotionFrame& f = m->frames.emplace_back();
    if (const std::string problem = DecodeFrame(*q, k, &f); !problem.empty()) {
      return Status::Corruption(db.name() + ": motion " + m->uuid + " frame " + std::to_string(q->ColumnInt(1)) + ": " +
                                problem);
    }
  }
}

// The joint_model row, when there is one: its format, its SHA-256 (when asked) and its
// bytes parsed into the forest (which checks their own check value).
Status ReadJointModel(SqliteConnection& db, const std::string& path, bool verify_sha, StoredJointModel* out) {
  Result<SqliteStatement> q = db.Prepare("SELECT format, sha256, bytes FROM joint_model WHERE id = 1");
  if (!q.ok()) return q.status();
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::Ok();
  const std::string format = q->ColumnText(0), stored_sha = q->ColumnText(1);
  const std::vector<uint8_t> bytes = q->ColumnBlob(2);
  Result<int> inference = JointModelInference(format, path);
  if (!inference.ok()) return inference.status();
  if (verify_sha && JointModelSha256(bytes) != stored_sha) {
    return Status::Corruption(path + ": joint model: content hash mismatch");
  }
  Result<forest::Forest> parsed = forest::ParseForest(bytes);
  if (!parsed.ok()) return Status::Corruption(path + ": joint model: " + parsed.status().message());
  out->forest = std::make_shared<const forest::Forest>(std::move(*parsed));
  out->sha256 = stored_sha;
  out->bytes = bytes.size();
  out->inference = *inference;
  return Status::Ok();
}

Status CheckMotions(const MotionDatabase& db, const std::vector<size_t>& declared, const LoadOptions& options) {
  for (size_t i = 0; i < db.motions.size(); ++i) {
    const Motion& m = db.motions[i];
    if (m.frames.size() != declared[i]) {
      return Status::Corruption(db.path + ": motion " + m.name + " declares " + std::to_string(declared[i]) +
                                " frames and has " + std::to_string(m.frames.size()));
    }
    if (options.verify_hashes && ContentHash(m.frames) != m.content_hash) {
      return Status::Corruption(db.path + ": motion " + m.name + " (" + m.uuid + "): content hash mismatch");
    }
  }
  if (options.verify_identity) {
    if (const std::string problem = IdentityProblem(db); !problem.empty()) {
      return Status::Corruption(db.path + ": " + problem);
    }
  }
  return Status::Ok();
}

Result<MotionDatabase> LoadOpen(SqliteConnection& db, const std::string& path, int file_version,
                                const LoadOptions& options) {
  MotionDatabase out;
  out.path = path;
  out.schema_version = file_version;
  Result<DescriptorParams> params = ReadDescriptorParams(db);
  if (!params.ok()) return params.status();
  if (options.expected != nullptr && !(*params == *options.expected)) {
    return Status::InvalidArgument(path + ": built with descriptor " + DescriptorParamsId(*params) +
                                   ", this program uses " + DescriptorParamsId(*options.expected) +
                                   ": re-enroll the motions with the current parameters");
  }
  out.params = *params;
  Result<std::string> identity = ReadMeta(db, "identity");
  if (!identity.ok()) return identity.status();
  out.identity = *identity;
  Result<std::vector<Motion>> motions = ReadMotionHeaders(db);
  if (!motions.ok()) return motions.status();
  out.motions = std::move(*motions);
  std::map<int64_t, size_t> index_of_id;
  std::vector<size_t> declared;
  Result<SqliteStatement> ids = db.Prepare("SELECT id, frame_count FROM motions ORDER BY id");
  if (!ids.ok()) return ids.status();
  for (size_t i = 0;; ++i) {
    Result<bool> row = ids->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    index_of_id[ids->ColumnInt(0)] = i;
    declared.push_back(static_cast<size_t>(ids->ColumnInt(1)));
  }
  DEPTHCAP_RETURN_IF_ERROR(ReadFrames(db, index_of_id, declared, &out));
  DEPTHCAP_RETURN_IF_ERROR(ReadJointModel(db, path, options.verify_joint_model, &out.joint_model));
  DEPTHCAP_RETURN_IF_ERROR(CheckMotions(out, declared, options));
  return out;
}

}  // namespace

std::string JointModelFormat(int inference) {
  return "DCFOREST " + std::to_string(forest::kModelVersion) + " inference " + std::to_string(inference);
}

Result<int> JointModelInference(const std::string& format, const std::string& path) {
  for (int inference = forest::kOldestInference; inference <= forest::kInferenceVersion; ++inference) {
    if (format == JointModelFormat(inference)) return inference;
  }
  return Status::NotSupported(path + ": joint model of format '" + format + "', this depthcap reads '" +
                              JointModelFormat(forest::kOldestInference) + "' to '" + JointModelFormat() +
                              "': its frames' live skeletons were made otherwise; enroll the motions again into a "
                              "new database created with the model (db create --joint-model)");
}

std::string JointModelSha256(const std::vector<uint8_t>& bytes) {
  Sha256 hash;
  hash.Update(bytes.data(), bytes.size());
  return hash.FinishHex();
}

std::string IdentityProblem(const MotionDatabase& db) {
  const std::string computed = DatabaseIdentity(db.params, db.motions, db.joint_model.sha256);
  if (computed == db.identity) return "";
  return "identity " + (db.identity.empty() ? std::string("(none)") : db.identity) + " in meta, content gives " +
         computed;
}

Result<std::string> ReadMeta(SqliteConnection& db, const std::string& key) {
  Result<SqliteStatement> q = db.Prepare("SELECT value FROM meta WHERE key = ?");
  if (!q.ok()) return q.status();
  q->BindText(1, key);
  Result<bool> row = q->Step();
  if (!row.ok()) return row.status();
  return *row ? q->ColumnText(0) : std::string();
}

Result<DescriptorParams> ReadDescriptorParams(SqliteConnection& db) {
  std::string values[4];
  const char* keys[4] = {"descriptor_params", "descriptor_m", "descriptor_k", "descriptor_both_signs"};
  for (int i = 0; i < 4; ++i) {
    Result<std::string> v = ReadMeta(db, keys[i]);
    if (!v.ok()) return v.status();
    if (v->empty()) return Status::Corruption(db.name() + ": meta has no " + keys[i]);
    values[i] = *v;
  }
  DescriptorParams p;
  p.sample_count = std::atoi(values[1].c_str());
  p.coefficients = std::atoi(values[2].c_str());
  p.both_signs = values[3] == "1";
  if (DescriptorParamsId(p) != values[0]) {
    return Status::NotSupported(db.name() + ": descriptors of format " + values[0] + " (this depthcap writes " +
                                DescriptorParamsId(p) + "): re-enroll the motions");
  }
  if (Status valid = ValidateDescriptorParams(p); !valid.ok()) return valid.WithContext(db.name());
  return p;
}

Result<std::vector<Motion>> ReadMotionHeaders(SqliteConnection& db) {
  Result<SqliteStatement> q =
      db.Prepare("SELECT uuid, name, action, source, fps, revision, created_at, content_hash FROM motions ORDER BY id");
  if (!q.ok()) return q.status();
  std::vector<Motion> out;
  for (;;) {
    Result<bool> row = q->Step();
    if (!row.ok()) return row.status();
    if (!*row) return out;
    Motion m;
    m.uuid = q->ColumnText(0);
    m.name = q->ColumnText(1);
    m.action = q->ColumnText(2);
    m.source = q->ColumnText(3);
    m.fps = q->ColumnDouble(4);
    m.revision = q->ColumnInt(5);
    m.created_at = q->ColumnText(6);
    m.content_hash = q->ColumnText(7);
    out.push_back(std::move(m));
  }
}

Result<MotionDatabase> LoadMotionDatabase(const std::string& path, const LoadOptions& options) {
  Result<std::unique_ptr<SqliteConnection>> file = SqliteConnection::Open(path, OpenMode::kReadOnly);
  if (!file.ok()) return file.status();
  SqliteConnection& db = **file;
  DEPTHCAP_RETURN_IF_ERROR(db.Exec("BEGIN", "cannot start reading"));
  Result<int> version = ReadSchemaVersion(db);
  if (!version.ok()) return version.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckSchemaVersion(path, *version));
  if (options.quick_check) DEPTHCAP_RETURN_IF_ERROR(QuickCheck(db));
  if (*version == kSchemaVersion) return LoadOpen(db, path, *version, options);
  Result<std::unique_ptr<SqliteConnection>> mem = MigratedInMemory(db);
  if (!mem.ok()) return mem.status();
  return LoadOpen(**mem, path, *version, options);
}

}  // namespace depthcap
