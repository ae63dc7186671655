// Writes never build on a damaged database: every path that changes an existing file
// (DatabaseEditor::Begin: enroll, remove, migrate; MergeMotions: import; merge) checks
// it as `db verify` does and refuses, naming the file and the problem, leaving the file
// byte for byte as it was. And import counts a motion given twice once.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include "lib/io/file_bytes.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

namespace fs = std::filesystem;
using testing::ExecSql;
using testing::MakeMotion;
using testing::QueryInt;

std::string Build(const std::string& dir, const std::string& name, const std::vector<Motion>& motions) {
  return testing::WriteDatabase(dir + "/" + name, motions);
}

// Zeroes the page-type byte of the page in the middle of the file: a B-tree page of
// the frames table (the file has no free pages), which SQLite then cannot read.
void DamageBtreePage(const std::string& path) {
  const int64_t page_size = QueryInt(path, "PRAGMA page_size");
  const int64_t pages = QueryInt(path, "PRAGMA page_count");
  REQUIRE(QueryInt(path, "PRAGMA freelist_count") == 0);
  REQUIRE(pages > 8);
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp((pages / 2 - 1) * page_size);
  f.put('\0');
  REQUIRE(f.good());
}

size_t FilesIn(const std::string& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

struct Damage {
  const char* what;
  std::function<void(const std::string&)> apply;
  const char* problem;  // in the refusal
};

const Damage kDamages[] = {
    {"a damaged B-tree", DamageBtreePage, "damaged database"},
    {"a changed frame",
     [](const std::string& p) { ExecSql(p, "UPDATE frames SET pixel_count = 7 WHERE frame_index = 3"); },
     "content hash mismatch"},
    {"an identity of zeros",
     [](const std::string& p) { ExecSql(p, "UPDATE meta SET value = '0000000000000000' WHERE key = 'identity'"); },
     "identity 0000000000000000 in meta, content gives "},
    {"a changed motion uuid",
     [](const std::string& p) {
       ExecSql(p, "UPDATE motions SET uuid = '00000000-0000-4000-8000-000000000000' WHERE id = 1");
     },
     "in meta, content gives "},
};

void ExpectRefused(const Status& s, const std::string& path, const char* problem) {
  INFO(s.ToString());
  CHECK(s.code() == StatusCode::kCorruption);
  CHECK_THAT(s.message(), Catch::Contains(path) && Catch::Contains("not changed") && Catch::Contains(problem));
}

TEST_CASE("every write refuses a database that verify rejects, and leaves it as it was", "[store][guard]") {
  for (const Damage& damage : kDamages) {
    INFO(damage.what);
    const std::string dir = testing::MakeTempDir();
    std::vector<Motion> motions;
    for (int i = 0; i < 12; ++i) motions.push_back(MakeMotion("m" + std::to_string(i), 40, i));
    const std::string path = Build(dir, "motions.db", motions);
    const std::string src = Build(dir, "src.db", {MakeMotion("new", 5, 99)});
    damage.apply(path);
    Result<VerifyReport> verified = VerifyDatabase(path);
    REQUIRE(verified.ok());
    REQUIRE_FALSE(verified->problems.empty());
    const std::vector<uint8_t> before = *ReadFileBytes(path);
    const size_t files = FilesIn(dir);

    Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);  // enroll, remove, migrate
    REQUIRE_FALSE(editor.ok());
    ExpectRefused(editor.status(), path, damage.problem);
    Result<MergeReport> imported = MergeMotions(path, DescriptorParams{}, {MakeMotion("new", 5, 98)});  // import
    REQUIRE_FALSE(imported.ok());
    ExpectRefused(imported.status(), path, damage.problem);
    Result<MergeReport> merged = MergeDatabases(path, src);
    REQUIRE_FALSE(merged.ok());
    ExpectRefused(merged.status(), path, damage.problem);

    CHECK(*ReadFileBytes(path) == before);
    CHECK(FilesIn(dir) == files);  // no temporary copy left behind
  }
}

TEST_CASE("a sound database is still changed, and a refusal lists at most three problems", "[store][guard]") {
  const std::string dir = testing::MakeTempDir();
  std::vector<Motion> motions;
  for (int i = 0; i < 5; ++i) motions.push_back(MakeMotion("m" + std::to_string(i), 4, i));
  const std::string path = Build(dir, "motions.db", motions);
  Result<MergeReport> added = MergeMotions(path, DescriptorParams{}, {MakeMotion("new", 3, 50)});
  REQUIRE(added.ok());
  CHECK(added->added == 1);
  ExecSql(path, "UPDATE frames SET pixel_count = 1");  // every motion's hash (not the identity: stored hashes)
  Result<VerifyReport> verified = VerifyDatabase(path);
  REQUIRE(verified.ok());
  CHECK(verified->problems.size() == 6);
  Result<std::unique_ptr<DatabaseEditor>> editor = DatabaseEditor::Begin(path);
  REQUIRE_FALSE(editor.ok());
  CHECK_THAT(editor.status().message(),
             Catch::Contains("(6 problems)") && Catch::Contains("; ...") && Catch::Contains("depthcap db verify"));
}

TEST_CASE("the daemon's load (identity verified) refuses an identity mismatch and gives the computed one",
          "[store][guard]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = Build(dir, "motions.db", {MakeMotion("a", 4, 1), MakeMotion("b", 4, 2)});
  LoadOptions checked;
  checked.verify_hashes = true;
  checked.verify_identity = true;
  Result<MotionDatabase> sound = LoadMotionDatabase(path, checked);
  REQUIRE(sound.ok());
  CHECK(sound->identity == DatabaseIdentity(sound->params, sound->motions));

  ExecSql(path, "UPDATE meta SET value = '0000000000000000' WHERE key = 'identity'");
  Result<MotionDatabase> zeros = LoadMotionDatabase(path, checked);
  REQUIRE_FALSE(zeros.ok());
  CHECK(zeros.status().code() == StatusCode::kCorruption);
  CHECK_THAT(
      zeros.status().message(),
      Catch::Contains(path) && Catch::Contains("identity 0000000000000000 in meta, content gives " + sound->identity));
  CHECK(LoadMotionDatabase(path).ok());  // without the option: what `db info` shows

  ExecSql(path, "UPDATE meta SET value = '" + sound->identity + "' WHERE key = 'identity'");
  ExecSql(path, "UPDATE motions SET uuid = '00000000-0000-4000-8000-000000000000' WHERE id = 1");
  Result<MotionDatabase> moved = LoadMotionDatabase(path, checked);
  REQUIRE_FALSE(moved.ok());
  CHECK_THAT(moved.status().message(), Catch::Contains("identity " + sound->identity + " in meta, content gives "));
}

TEST_CASE("import counts a motion given twice once, and says so", "[store][merge]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = dir + "/motions.db";
  const Motion a = MakeMotion("a", 3, 1);
  Result<MergeReport> first = MergeMotions(path, DescriptorParams{}, {a, MakeMotion("b", 2, 2), a});
  REQUIRE(first.ok());
  CHECK(first->added == 2);
  CHECK(first->duplicates == 1);
  CHECK(LoadMotionDatabase(path)->motions.size() == 2);

  Motion newer = MakeMotion("a", 4, 3);
  newer.uuid = a.uuid;
  newer.revision = 2;
  Result<MergeReport> again = MergeMotions(path, DescriptorParams{}, {a, newer, a});
  REQUIRE(again.ok());
  CHECK(again->added == 0);
  CHECK(again->replaced == 1);  // the highest revision of the three
  CHECK(again->unchanged == 0);
  CHECK(again->duplicates == 2);
  Result<MotionDatabase> db = LoadMotionDatabase(path, {nullptr, true, true});
  REQUIRE(db.ok());
  REQUIRE(db->motions.size() == 2);
  for (const Motion& m : db->motions) {
    if (m.uuid == a.uuid) CHECK(m.revision == 2);
  }
}

}  // namespace
}  // namespace depthcap
