#include <catch2/catch.hpp>

#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>

#include "lib/descriptor/projection.h"
#include "lib/store/codec.h"
#include "lib/store/load.h"
#include "lib/store/schema.h"
#include "lib/store/sha256.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

using testing::MakeMotion;

std::string NewDatabase(const std::vector<Motion>& motions, const DescriptorParams& params = {}) {
  return testing::WriteDatabase(testing::MakeTempDir() + "/motions.db", motions, params);
}

TEST_CASE("a database round-trips motions, frames, skeletons and statistics", "[store]") {
  const Motion a = MakeMotion("a01_s01_e01", 5, 1);
  const Motion b = MakeMotion("a02_s01_e01", 3, 2);
  const std::string path = NewDatabase({a, b});
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(db.ok());
  CHECK(db->schema_version == kSchemaVersion);
  CHECK(db->params == DescriptorParams{});
  REQUIRE(db->motions.size() == 2);
  CHECK(db->frame_count() == 8);
  const Motion& got = db->motions[0];
  CHECK(got.uuid == a.uuid);
  CHECK(got.name == a.name);
  CHECK(got.source == a.source);
  CHECK(got.content_hash == a.content_hash);
  REQUIRE(got.frames.size() == 5);
  CHECK(got.frames[4].descriptor == a.frames[4].descriptor);
  CHECK(got.frames[4].skeleton[Joint::kHead].position.z == a.frames[4].skeleton[Joint::kHead].position.z);
  CHECK(got.frames[4].stats.centroid_mm.y == a.frames[4].stats.centroid_mm.y);
  CHECK(ContentHash(got.frames) == a.content_hash);
  CHECK(db->identity == DatabaseIdentity(db->params, {a, b}));
}

TEST_CASE("a database built with other descriptor parameters is refused", "[store]") {
  DescriptorParams other;
  other.coefficients = 8;
  const std::string path = NewDatabase({MakeMotion("m", 2, 1, 8)}, other);
  const DescriptorParams mine;
  Result<MotionDatabase> db = LoadMotionDatabase(path, {&mine, false, true});
  REQUIRE_FALSE(db.ok());
  CHECK(db.status().code() == StatusCode::kInvalidArgument);
  CHECK_THAT(db.status().message(), Catch::Contains("fd1-m128-k8-pos") && Catch::Contains("fd1-m128-k16-pos"));
  CHECK(LoadMotionDatabase(path, {&other, false, true}).ok());
}

TEST_CASE("an editor without Commit leaves the file as it was and no temp file", "[store]") {
  const Motion a = MakeMotion("a", 2, 1);
  const std::string path = NewDatabase({a});
  {
    auto editor = DatabaseEditor::Begin(path);
    REQUIRE(editor.ok());
    REQUIRE((*editor)->PutMotion(MakeMotion("b", 2, 2)).ok());
  }
  Result<MotionDatabase> db = LoadMotionDatabase(path);
  REQUIRE(db.ok());
  CHECK(db->motions.size() == 1);
  CHECK_FALSE(std::filesystem::exists(path + ".tmp-" + std::to_string(getpid())));
}

TEST_CASE("PutMotion refuses a wrong hash and a wrong descriptor length", "[store]") {
  auto editor = DatabaseEditor::BeginNew(testing::MakeTempDir() + "/x.db", DescriptorParams{});
  REQUIRE(editor.ok());
  Motion bad = MakeMotion("a", 2, 1);
  bad.content_hash[0] = bad.content_hash[0] == '0' ? '1' : '0';
  CHECK((*editor)->PutMotion(bad).code() == StatusCode::kInvalidArgument);
  CHECK((*editor)->PutMotion(MakeMotion("b", 2, 1, 8)).code() == StatusCode::kInvalidArgument);
}

// Version 1 as it was shipped: no source, no revision (so its identity is that of
// revision 1, what the migration gives; writes refuse a file whose identity is wrong).
void WriteVersion1(const std::string& path, const Motion& m) {
  REQUIRE(m.revision == 1);
  const std::string identity = DatabaseIdentity(DescriptorParams{}, {m});
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  const std::string sql =
      "CREATE TABLE meta (key TEXT PRIMARY KEY NOT NULL, value TEXT NOT NULL) WITHOUT ROWID;"
      "CREATE TABLE motions (id INTEGER PRIMARY KEY, uuid TEXT NOT NULL UNIQUE, name TEXT NOT NULL,"
      " action TEXT NOT NULL, fps REAL NOT NULL, frame_count INTEGER NOT NULL, created_at TEXT NOT NULL,"
      " content_hash TEXT NOT NULL);"
      "CREATE TABLE frames (motion_id INTEGER NOT NULL REFERENCES motions(id) ON DELETE CASCADE,"
      " frame_index INTEGER NOT NULL, descriptor BLOB NOT NULL, skeleton BLOB NOT NULL,"
      " pixel_count INTEGER NOT NULL, min_u INTEGER NOT NULL, min_v INTEGER NOT NULL, max_u INTEGER NOT NULL,"
      " max_v INTEGER NOT NULL, centroid_u REAL NOT NULL, centroid_v REAL NOT NULL,"
      " median_depth_mm INTEGER NOT NULL, centroid_x_mm REAL NOT NULL, centroid_y_mm REAL NOT NULL,"
      " centroid_z_mm REAL NOT NULL, PRIMARY KEY (motion_id, frame_index)) WITHOUT ROWID;"
      "INSERT INTO meta VALUES('descriptor_params','fd1-m128-k16-pos'),('descriptor_m','128'),"
      "('descriptor_k','16'),('descriptor_both_signs','0'),('identity','" +
      identity +
      "');"
      "INSERT INTO motions VALUES(1,'" +
      m.uuid + "','" + m.name + "','wave',15,0,'2025-01-01T00:00:00Z','" + ContentHash({}) +
      "');"
      "PRAGMA user_version = 1;";
  REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
}

TEST_CASE("a version-1 file is loaded through the migration, and migrated on edit", "[store][migration]") {
  const std::string path = testing::MakeTempDir() + "/v1.db";
  Motion m = MakeMotion("old_motion", 0, 1);
  WriteVersion1(path, m);
  Result<MotionDatabase> db = LoadMotionDatabase(path);
  REQUIRE(db.ok());
  CHECK(db->schema_version == 1);
  REQUIRE(db->motions.size() == 1);
  CHECK(db->motions[0].revision == 1);
  CHECK(db->motions[0].source.empty());
  auto editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  REQUIRE((*editor)->PutMotion(MakeMotion("new_motion", 2, 2)).ok());
  REQUIRE((*editor)->Commit().ok());
  Result<MotionDatabase> after = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(after.ok());
  CHECK(after->schema_version == kSchemaVersion);
  CHECK(after->motions.size() == 2);
  CHECK(after->identity == DatabaseIdentity(after->params, after->motions));
}

// Version 2 as it was shipped: frames without live_skeleton, no joint_model table.
void WriteVersion2(const std::string& path, const Motion& m) {
  const std::string file = NewDatabase({m});
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(file.c_str(), &db) == SQLITE_OK);
  const std::string sql =
      "CREATE TABLE f2 AS SELECT motion_id, frame_index, descriptor, skeleton, pixel_count, min_u, min_v, max_u,"
      " max_v, centroid_u, centroid_v, median_depth_mm, centroid_x_mm, centroid_y_mm, centroid_z_mm FROM frames;"
      "DROP TABLE frames; ALTER TABLE f2 RENAME TO frames; DROP TABLE joint_model; PRAGMA user_version = 2;";
  REQUIRE(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  std::filesystem::rename(file, path);
}

Motion WithLive(Motion m) {
  for (MotionFrame& f : m.frames) {
    f.has_live = true;
    for (size_t j = 0; j < kJointCount; ++j) {
      f.live.joints[j].position = {10.0f + static_cast<float>(j), -20.5f, 2100.25f};
      f.live.joints[j].confidence = j % 2 ? 1.0f : 0.5f;
    }
  }
  m.content_hash = ContentHash(m.frames);
  return m;
}

TEST_CASE("the live skeleton round-trips and enters the content hash only when present", "[store]") {
  const Motion plain = MakeMotion("plain", 3, 4);
  Motion ignored = plain;
  ignored.frames[1].live.joints[3].position.x = 99;  // has_live false: not part of the content
  CHECK(ContentHash(ignored.frames) == plain.content_hash);
  const Motion live = WithLive(plain);
  CHECK(live.content_hash != plain.content_hash);
  const std::string path = NewDatabase({live, MakeMotion("other", 2, 5)});
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(db.ok());
  const MotionFrame& f = db->motions[0].frames[2];
  REQUIRE(f.has_live);
  CHECK(f.live[Joint::kRightHand].position.x == live.frames[2].live[Joint::kRightHand].position.x);
  CHECK(f.live[Joint::kRightHand].confidence == live.frames[2].live[Joint::kRightHand].confidence);
  CHECK_FALSE(db->motions[1].frames[0].has_live);
  CHECK(ContentHash(db->motions[0].frames) == live.content_hash);
}

TEST_CASE("a version-2 file migrates to the current schema: frames without a live skeleton, hashes unchanged",
          "[store][migration]") {
  const std::string path = testing::MakeTempDir() + "/v2.db";
  const Motion m = MakeMotion("v2_motion", 4, 3);
  WriteVersion2(path, m);
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(db.ok());
  CHECK(db->schema_version == 2);
  REQUIRE(db->motions.size() == 1);
  CHECK_FALSE(db->motions[0].frames[0].has_live);
  CHECK(db->motions[0].content_hash == m.content_hash);
  auto editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  REQUIRE((*editor)->PutMotion(WithLive(MakeMotion("v3_motion", 2, 6))).ok());
  REQUIRE((*editor)->Commit().ok());
  Result<MotionDatabase> after = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(after.ok());
  CHECK(after->schema_version == kSchemaVersion);
  REQUIRE(after->motions.size() == 2);
  CHECK_FALSE(after->motions[0].frames[0].has_live);
  CHECK(after->motions[1].frames[1].has_live);
}

int FileUserVersion(const std::string& path) {
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &db) == SQLITE_OK);
  sqlite3_stmt* q = nullptr;
  REQUIRE(sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &q, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_step(q) == SQLITE_ROW);
  const int version = sqlite3_column_int(q, 0);
  sqlite3_finalize(q);
  sqlite3_close(db);
  return version;
}

// Version 3 as it was shipped: frames with live_skeleton, without projection, no
// joint_model table.
void WriteVersion3(const std::string& path, const Motion& m) {
  const std::string file = NewDatabase({m});
  sqlite3* db = nullptr;
  REQUIRE(sqlite3_open(file.c_str(), &db) == SQLITE_OK);
  const char* sql = "ALTER TABLE frames DROP COLUMN projection; DROP TABLE joint_model; PRAGMA user_version = 3;";
  REQUIRE(sqlite3_exec(db, sql, nullptr, nullptr, nullptr) == SQLITE_OK);
  sqlite3_close(db);
  std::filesystem::rename(file, path);
  REQUIRE(FileUserVersion(path) == 3);
}

Motion WithProjection(Motion m, size_t every = 1) {
  for (size_t i = 0; i < m.frames.size(); i += every) {
    m.frames[i].projection.resize(kProjectionValues);
    for (size_t k = 0; k < kProjectionValues; ++k) {
      m.frames[i].projection[k] = static_cast<uint16_t>(40000 - 1000 * k - 7 * i);
    }
  }
  m.content_hash = ContentHash(m.frames);
  return m;
}

TEST_CASE("a version-3 file migrates to the current schema: no projections, hashes and identity unchanged",
          "[store][migration]") {
  const std::string path = testing::MakeTempDir() + "/v3.db";
  const Motion m = WithLive(MakeMotion("v3_motion", 4, 8));
  WriteVersion3(path, m);
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});  // migrated in memory
  REQUIRE(db.ok());
  CHECK(db->schema_version == 3);
  REQUIRE(db->motions.size() == 1);
  for (const MotionFrame& f : db->motions[0].frames) {
    CHECK(f.has_live);
    CHECK(f.projection.empty());
  }
  CHECK(db->motions[0].content_hash == m.content_hash);
  CHECK(ContentHash(db->motions[0].frames) == m.content_hash);
  CHECK(db->identity == DatabaseIdentity(db->params, {m}));
  CHECK(FileUserVersion(path) == 3);  // loading never writes
  auto editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  REQUIRE((*editor)->PutMotion(WithProjection(MakeMotion("v4_motion", 3, 9))).ok());
  REQUIRE((*editor)->Commit().ok());
  CHECK(FileUserVersion(path) == kSchemaVersion);
  Result<MotionDatabase> after = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(after.ok());
  CHECK(after->schema_version == kSchemaVersion);
  REQUIRE(after->motions.size() == 2);
  CHECK(after->motions[0].content_hash == m.content_hash);
  CHECK(after->motions[0].frames[0].projection.empty());
  REQUIRE(after->motions[1].frames[2].projection.size() == kProjectionValues);
  CHECK(after->identity == DatabaseIdentity(after->params, after->motions));
}

TEST_CASE("the projection round-trips and enters the content hash only when present", "[store]") {
  const Motion plain = MakeMotion("plain", 5, 11);
  Motion some = WithProjection(plain, 2);  // frames 0, 2, 4
  some.uuid = NewUuid();                   // another motion of the same frames
  some.name = "some";
  CHECK(some.content_hash != plain.content_hash);
  Motion changed = some;
  changed.frames[2].projection[15] ^= 1;
  CHECK(ContentHash(changed.frames) != some.content_hash);
  const std::string path = NewDatabase({some, plain});
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(db.ok());
  REQUIRE(db->motions.size() == 2);
  const Motion& got = db->motions[0];
  REQUIRE(got.frames.size() == 5);
  for (size_t i = 0; i < 5; ++i) {
    INFO("frame " << i);
    CHECK(got.frames[i].projection == some.frames[i].projection);
    CHECK(got.frames[i].projection.size() == (i % 2 == 0 ? kProjectionValues : 0));
  }
  CHECK(ContentHash(got.frames) == some.content_hash);
  for (const MotionFrame& f : db->motions[1].frames) CHECK(f.projection.empty());
  CHECK(db->motions[1].content_hash == plain.content_hash);
}

TEST_CASE("content hashes with and without projections match an independent computation", "[store]") {
  // SHA-256 of the bytes docs/database.md lists, computed outside depthcap (Python's
  // struct and hashlib) for MakeMotion("...", 3, 4): without projections (the hash
  // schemas 2 and 3 give these frames), and with WithProjection(.., 2) (frames 0, 2).
  const Motion plain = MakeMotion("golden", 3, 4);
  CHECK(plain.content_hash == "b65b12aa9831446a090500ccaffde6fcb9ff92ed0502dc0e87a3c8fcc8461634");
  CHECK(WithProjection(plain, 2).content_hash == "a8aad8378b6a2d6b7c2a7f64065c9cfc2097862e45b2d9673a189d8fbb8b9ec4");
}

TEST_CASE("PutMotion refuses a projection of the wrong length", "[store]") {
  auto editor = DatabaseEditor::BeginNew(testing::MakeTempDir() + "/p.db", DescriptorParams{});
  REQUIRE(editor.ok());
  Motion bad = MakeMotion("short_projection", 2, 1);
  bad.frames[1].projection.assign(kProjectionValues - 1, 5);
  bad.content_hash = ContentHash(bad.frames);
  const Status s = (*editor)->PutMotion(bad);
  CHECK(s.code() == StatusCode::kInvalidArgument);
  CHECK_THAT(s.message(), Catch::Contains("projection"));
  CHECK((*editor)->PutMotion(WithProjection(MakeMotion("ok", 2, 1))).ok());
}

// The canonical bytes of docs/database.md written one value at a time with the
// codec's little-endian writers (how ContentHash encoded frames before it copied whole
// arrays), for comparing the two.
std::string ReferenceContentHash(const std::vector<MotionFrame>& frames) {
  Sha256 hash(Sha256Code::kPortable);
  for (const MotionFrame& f : frames) {
    std::vector<uint8_t> b;
    AppendU32(&b, f.frame_index);
    AppendU32(&b, static_cast<uint32_t>(f.descriptor.values.size()));
    for (uint16_t v : f.descriptor.values) AppendU16(&b, v);
    AppendSkeleton(&b, f.skeleton);
    const StoredPersonStats& s = f.stats;
    AppendU32(&b, s.pixel_count);
    for (int32_t v : {s.min_u, s.min_v, s.max_u, s.max_v}) AppendU32(&b, static_cast<uint32_t>(v));
    for (float v : {s.centroid_px.u, s.centroid_px.v}) AppendFloat(&b, v);
    AppendU16(&b, s.median_depth_mm);
    for (float v : {s.centroid_mm.x, s.centroid_mm.y, s.centroid_mm.z}) AppendFloat(&b, v);
    if (f.has_live) {
      b.insert(b.end(), {'L', 'I', 'V', 'E'});
      AppendSkeleton(&b, f.live);
    }
    if (!f.projection.empty()) {
      b.insert(b.end(), {'P', 'R', 'O', 'J'});
      for (uint16_t v : f.projection) AppendU16(&b, v);
    }
    hash.Update(b.data(), b.size());
  }
  return hash.FinishHex();
}

TEST_CASE("content hashes equal the value-by-value encoding, live skeletons and projections included", "[store]") {
  // Frames with and without each optional part, negative box corners, K = 16 and 7.
  for (int k : {16, 7}) {
    Motion m = WithProjection(WithLive(MakeMotion("mixed", 6, 11, k)), 2);
    m.frames[3].has_live = false;
    m.frames[4].stats.min_u = -5;
    m.frames[5].skeleton.joints[14].confidence = -0.0f;
    INFO("K = " << k);
    CHECK(ContentHash(m.frames) == ReferenceContentHash(m.frames));
    CHECK(ContentHash(m.frames, Sha256Code::kPortable) == ReferenceContentHash(m.frames));
  }
}

}  // namespace
}  // namespace depthcap
