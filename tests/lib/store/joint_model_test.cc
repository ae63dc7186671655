// The joint model stored with a database (schema 5): round trip, identity, the
// refusals that keep live skeletons comparable, damage, migration, merge and export.
#include <catch2/catch.hpp>

#include <filesystem>

#include "lib/forest/estimate.h"
#include "lib/forest/model_bytes.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/schema.h"
#include "lib/store/text_format.h"
#include "lib/store/verify.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

using testing::MakeMotion;

// A valid model: one tree that is one leaf, one vote per joint, `dx` mm to the right.
std::vector<uint8_t> TinyModel(int16_t dx) {
  forest::Tree tree;
  tree.leaf_begin = {0, static_cast<uint32_t>(kJointCount)};
  for (size_t j = 0; j < kJointCount; ++j) tree.votes.push_back({dx, 0, 0, static_cast<uint8_t>(j), 255});
  forest::Forest f;
  f.trees.push_back(tree);
  return forest::SerializeForest(f);
}

// A new database at dir/name with `model` (none when empty), then `motions`.
std::string WithModel(const std::string& dir, const std::string& name, const std::vector<uint8_t>& model,
                      const std::vector<Motion>& motions = {}) {
  const std::string path = dir + "/" + name;
  auto editor = DatabaseEditor::BeginNew(path, DescriptorParams{});
  REQUIRE(editor.ok());
  if (!model.empty()) REQUIRE((*editor)->SetJointModel(model).ok());
  for (const Motion& m : motions) REQUIRE((*editor)->PutMotion(m).ok());
  REQUIRE((*editor)->Commit().ok());
  return path;
}

TEST_CASE("a database keeps its joint model: bytes, hash and identity", "[store][joint_model]") {
  const std::string dir = testing::MakeTempDir();
  const std::vector<uint8_t> model = TinyModel(40);
  const Motion m = MakeMotion("m", 3, 1);
  const std::string path = WithModel(dir, "model.db", model, {m});
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true, true});
  REQUIRE(db.ok());
  REQUIRE(db->joint_model.present());
  CHECK(db->joint_model.sha256 == JointModelSha256(model));
  CHECK(db->joint_model.bytes == model.size());
  CHECK(forest::SerializeForest(*db->joint_model.forest) == model);
  CHECK(db->identity == DatabaseIdentity(db->params, db->motions, JointModelSha256(model)));
  // The model is part of the identity: the same motions without it differ.
  const std::string plain = WithModel(dir, "plain.db", {}, {m});
  Result<MotionDatabase> without = LoadMotionDatabase(plain);
  REQUIRE(without.ok());
  CHECK_FALSE(without->joint_model.present());
  CHECK(without->identity != db->identity);
  CHECK(without->identity == DatabaseIdentity(without->params, without->motions));
}

TEST_CASE("a joint model is refused after motions, and bytes that are not one", "[store][joint_model]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = WithModel(dir, "motions.db", {}, {MakeMotion("m", 2, 1)});
  const std::string before = LoadMotionDatabase(path)->identity;
  auto editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  const Status late = (*editor)->SetJointModel(TinyModel(1));
  CHECK(late.code() == StatusCode::kInvalidArgument);
  CHECK_THAT(late.message(), Catch::Contains(path) && Catch::Contains("1 motions enrolled without"));
  std::vector<uint8_t> broken = TinyModel(1);
  broken[0] = 'X';
  const Status junk = (*editor)->SetJointModel(broken);
  CHECK(junk.code() == StatusCode::kInvalidArgument);
  CHECK_THAT(junk.message(), Catch::Contains("not a joint model"));
  editor->reset();
  CHECK(LoadMotionDatabase(path)->identity == before);
  // The model it already has may be set again (nothing changes).
  const std::vector<uint8_t> model = TinyModel(2);
  const std::string with = WithModel(dir, "with.db", model, {MakeMotion("m", 2, 1)});
  auto again = DatabaseEditor::Begin(with);
  REQUIRE(again.ok());
  CHECK((*again)->SetJointModel(model).ok());
}

TEST_CASE("a damaged joint model is named on load and by verify, and blocks writes", "[store][joint_model]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = WithModel(dir, "model.db", TinyModel(7), {MakeMotion("m", 2, 1)});
  // One byte of the magic changed, its stored hash kept: the daemon's load finds it
  // by the model's own check, a verifying load by the hash first.
  testing::ExecSql(path,
                   "UPDATE joint_model SET bytes = CAST(replace(CAST(bytes AS TEXT), 'DCFOREST', 'DCFORESX') "
                   "AS BLOB)",
                   1);
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true, true});
  REQUIRE_FALSE(db.ok());
  CHECK(db.status().code() == StatusCode::kCorruption);
  CHECK_THAT(db.status().message(), Catch::Contains(path) && Catch::Contains("joint model: forest model:"));
  LoadOptions verifying;
  verifying.verify_joint_model = true;
  db = LoadMotionDatabase(path, verifying);
  REQUIRE_FALSE(db.ok());
  CHECK_THAT(db.status().message(), Catch::Contains(path) && Catch::Contains("joint model: content hash mismatch"));
  Result<VerifyReport> report = VerifyDatabase(path);
  REQUIRE(report.ok());
  REQUIRE_FALSE(report->problems.empty());
  CHECK_THAT(report->problems[0], Catch::Contains("joint model"));
  CHECK_FALSE(DatabaseEditor::Begin(path).ok());
  // A hash that matches bytes that do not parse.
  testing::ExecSql(path,
                   "UPDATE joint_model SET bytes = X'00010203', sha256 = '" + JointModelSha256({0, 1, 2, 3}) + "'", 1);
  db = LoadMotionDatabase(path);
  REQUIRE_FALSE(db.ok());
  CHECK_THAT(db.status().message(), Catch::Contains("joint model:"));
  testing::ExecSql(path, "UPDATE joint_model SET format = 'DCFOREST 9'", 1);
  CHECK(LoadMotionDatabase(path).status().code() == StatusCode::kNotSupported);
  // Another version is not damage: verify and every write say what it is instead.
  report = VerifyDatabase(path);
  REQUIRE_FALSE(report.ok());
  CHECK(report.status().code() == StatusCode::kNotSupported);
  CHECK_THAT(report.status().message(),
             Catch::Contains("format 'DCFOREST 9'") && Catch::Contains("enroll the motions again"));
  const Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);
  REQUIRE_FALSE(editor.ok());
  CHECK(editor.status().code() == StatusCode::kNotSupported);
}

TEST_CASE("each inference this depthcap runs is read from its format, others refused", "[store][joint_model]") {
  for (int inference = forest::kOldestInference; inference <= forest::kInferenceVersion; ++inference) {
    const Result<int> read = JointModelInference(JointModelFormat(inference), "x.db");
    REQUIRE(read.ok());
    CHECK(*read == inference);
  }
  for (const std::string& other : {JointModelFormat(forest::kOldestInference - 1),
                                   JointModelFormat(forest::kInferenceVersion + 1), std::string("DCFOREST 9"),
                                   "DCFOREST " + std::to_string(forest::kModelVersion + 1) + " inference " +
                                       std::to_string(forest::kInferenceVersion)}) {
    const Result<int> read = JointModelInference(other, "x.db");
    REQUIRE_FALSE(read.ok());
    CHECK(read.status().code() == StatusCode::kNotSupported);
    CHECK_THAT(read.status().message(), Catch::Contains("x.db: joint model of format '" + other + "'") &&
                                            Catch::Contains("reads '" + JointModelFormat(forest::kOldestInference) +
                                                            "' to '" + JointModelFormat() + "'"));
  }
}

TEST_CASE("an older inference's database is read, written and exported with it", "[store][joint_model]") {
  REQUIRE(forest::kOldestInference < forest::kInferenceVersion);
  const int older = forest::kOldestInference;
  const std::string dir = testing::MakeTempDir();
  const std::vector<uint8_t> model = TinyModel(6);
  const std::string path = WithModel(dir, "older.db", model, {MakeMotion("a", 2, 1)});
  testing::ExecSql(path, "UPDATE joint_model SET format = '" + JointModelFormat(older) + "'", 1);
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true, true});
  REQUIRE(db.ok());
  CHECK(db->joint_model.inference == older);
  Result<VerifyReport> report = VerifyDatabase(path);
  REQUIRE(report.ok());
  CHECK(report->problems.empty());
  {  // A write keeps the file's inference.
    auto editor = DatabaseEditor::Begin(path);
    REQUIRE(editor.ok());
    Result<StoredJointModel> held = (*editor)->JointModel();
    REQUIRE(held.ok());
    CHECK(held->inference == older);
    REQUIRE((*editor)->PutMotion(MakeMotion("b", 3, 2)).ok());
    REQUIRE((*editor)->Commit().ok());
  }
  db = LoadMotionDatabase(path);
  REQUIRE(db.ok());
  CHECK(db->joint_model.inference == older);
  CHECK(db->motions.size() == 2);
  // Export, import and merge into a new file keep it.
  Result<ImportedMotions> parsed = ParseExportText(ExportText(db->params, db->motions, db->joint_model), "x.txt");
  REQUIRE(parsed.ok());
  CHECK(parsed->joint_model.inference == older);
  const std::string imported = dir + "/imported.db", merged = dir + "/merged.db";
  REQUIRE(MergeMotions(imported, parsed->params, parsed->motions, parsed->joint_model).ok());
  REQUIRE(MergeDatabases(merged, path).ok());
  for (const std::string& copy : {imported, merged}) {
    Result<MotionDatabase> c = LoadMotionDatabase(copy);
    REQUIRE(c.ok());
    CHECK(c->joint_model.inference == older);
    CHECK(c->identity == db->identity);
  }
  // Today's database of the same model does not take its motions.
  const std::string today = WithModel(dir, "today.db", model);
  Result<MergeReport> r = MergeDatabases(today, path);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.status().message(),
             Catch::Contains("(inference " + std::to_string(older) + ")") && Catch::Contains("do not compare"));
}

TEST_CASE("a version-4 file migrates to 5 without a joint model, identity unchanged", "[store][migration]") {
  const std::string dir = testing::MakeTempDir();
  const Motion m = MakeMotion("v4", 3, 2);
  const std::string path = WithModel(dir, "v4.db", {}, {m});
  testing::ExecSql(path, "DROP TABLE joint_model; PRAGMA user_version = 4;");
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true, true});
  REQUIRE(db.ok());
  CHECK(db->schema_version == 4);
  CHECK_FALSE(db->joint_model.present());
  CHECK(db->identity == DatabaseIdentity(db->params, {m}));
  auto editor = DatabaseEditor::Begin(path);
  REQUIRE(editor.ok());
  REQUIRE((*editor)->Commit().ok());
  CHECK(testing::QueryInt(path, "PRAGMA user_version") == kSchemaVersion);
  CHECK(testing::QueryInt(path, "SELECT count(*) FROM joint_model") == 0);
}

TEST_CASE("merge carries the joint model to a new file and refuses another model", "[store][joint_model]") {
  const std::string dir = testing::MakeTempDir();
  const std::vector<uint8_t> model = TinyModel(3);
  const std::string src = WithModel(dir, "src.db", model, {MakeMotion("a", 2, 1)});
  const std::string fresh = dir + "/fresh.db";
  REQUIRE(MergeDatabases(fresh, src).ok());
  Result<MotionDatabase> merged = LoadMotionDatabase(fresh);
  REQUIRE(merged.ok());
  CHECK(merged->joint_model.sha256 == JointModelSha256(model));
  CHECK(merged->identity == LoadMotionDatabase(src)->identity);
  for (const std::vector<uint8_t>& other : {std::vector<uint8_t>{}, TinyModel(4)}) {
    const std::string dst =
        WithModel(dir, "dst" + std::to_string(other.size()) + ".db", other, {MakeMotion("b", 2, 2)});
    const std::string before = LoadMotionDatabase(dst)->identity;
    Result<MergeReport> r = MergeDatabases(dst, src);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == StatusCode::kInvalidArgument);
    CHECK_THAT(r.status().message(), Catch::Contains(dst) && Catch::Contains("do not compare"));
    CHECK(LoadMotionDatabase(dst)->identity == before);
  }
}

TEST_CASE("export and import keep the joint model; a damaged model line is refused", "[store][export]") {
  const std::string dir = testing::MakeTempDir();
  const std::vector<uint8_t> model = TinyModel(5);
  const std::string src = WithModel(dir, "src.db", model, {MakeMotion("a", 2, 1), MakeMotion("b", 3, 2)});
  Result<MotionDatabase> db = LoadMotionDatabase(src);
  REQUIRE(db.ok());
  const std::string text = ExportText(db->params, db->motions, db->joint_model);
  Result<ImportedMotions> parsed = ParseExportText(text, "x.txt");
  REQUIRE(parsed.ok());
  CHECK(parsed->joint_model.sha256 == db->joint_model.sha256);
  const std::string dst = dir + "/dst.db";
  REQUIRE(MergeMotions(dst, parsed->params, parsed->motions, parsed->joint_model).ok());
  CHECK(LoadMotionDatabase(dst)->identity == db->identity);
  // One base64 character changed: the hash no longer matches.
  std::string bad = text;
  const size_t at = bad.find("joint-model ") + 12 + 64 + 1 + 20;
  bad[at] = bad[at] == 'A' ? 'B' : 'A';
  Result<ImportedMotions> refused = ParseExportText(bad, "bad.txt");
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(refused.status().message(), Catch::Contains("bad.txt:3: joint model: content hash mismatch"));
  std::string cut = text;
  cut.erase(cut.find("joint-model ") + 12 + 64 + 1 + 10, 1);  // a length not a multiple of 4
  CHECK_THAT(ParseExportText(cut, "cut.txt").status().message(), Catch::Contains("cut.txt:3: bad joint-model line"));
}

}  // namespace
}  // namespace depthcap
