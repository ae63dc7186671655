// Bad files never crash the loader and always get a message naming the file.
#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "lib/descriptor/projection.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/schema.h"
#include "lib/store/sqlite.h"
#include "lib/store/verify.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

using testing::ExecSql;

std::string DatabaseWithFrames(int motions) {
  std::vector<Motion> generated;
  for (int i = 0; i < motions; ++i) generated.push_back(testing::MakeMotion("m" + std::to_string(i), 40, i));
  return testing::WriteDatabase(testing::MakeTempDir() + "/motions.db", generated);
}

void ExpectFailure(const std::string& path, StatusCode code) {
  Result<MotionDatabase> db = LoadMotionDatabase(path);
  REQUIRE_FALSE(db.ok());
  INFO(db.status().ToString());
  CHECK(db.status().code() == code);
  CHECK_THAT(db.status().message(), Catch::Contains(path));
}

TEST_CASE("a missing file is NotFound", "[store][faults]") {
  ExpectFailure(testing::MakeTempDir() + "/absent.db", StatusCode::kNotFound);
}

TEST_CASE("garbage bytes are Corruption", "[store][faults]") {
  const std::string path = testing::MakeTempDir() + "/garbage.db";
  std::ofstream(path) << std::string(5000, 'x');
  ExpectFailure(path, StatusCode::kCorruption);
  const std::string empty_header = testing::MakeTempDir() + "/header.db";
  std::ofstream(empty_header) << "SQLite format 3" << std::string(1, '\0') << std::string(200, '\xff');
  ExpectFailure(empty_header, StatusCode::kCorruption);
}

TEST_CASE("a truncated file is Corruption", "[store][faults]") {
  const std::string path = DatabaseWithFrames(30);
  const auto size = std::filesystem::file_size(path);
  REQUIRE(size > 16384);
  for (const auto keep : {size / 2, size - 4096, size_t{4096} + 100}) {
    const std::string cut = path + ".cut";
    std::filesystem::copy_file(path, cut, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(cut, keep);
    INFO("kept " << keep << " of " << size << " bytes");
    ExpectFailure(cut, StatusCode::kCorruption);
    Result<VerifyReport> report = VerifyDatabase(cut);
    CHECK((!report.ok() || !report->problems.empty()));
  }
}

TEST_CASE("a file locked exclusively by another connection is Busy", "[store][faults]") {
  const std::string path = DatabaseWithFrames(1);
  sqlite3* holder = nullptr;
  REQUIRE(sqlite3_open(path.c_str(), &holder) == SQLITE_OK);
  REQUIRE(sqlite3_exec(holder, "PRAGMA locking_mode = EXCLUSIVE; BEGIN EXCLUSIVE;", nullptr, nullptr, nullptr) ==
          SQLITE_OK);
  ExpectFailure(path, StatusCode::kBusy);
  sqlite3_exec(holder, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  CHECK(LoadMotionDatabase(path).ok());
}

TEST_CASE("a schema from the future is NotSupported", "[store][faults]") {
  const std::string path = DatabaseWithFrames(1);
  ExecSql(path, "PRAGMA user_version = " + std::to_string(kSchemaVersion + 1));
  ExpectFailure(path, StatusCode::kNotSupported);
  Result<MotionDatabase> r = LoadMotionDatabase(path);
  CHECK_THAT(r.status().message(), Catch::Contains("newer"));
  CHECK_FALSE(DatabaseEditor::Begin(path).ok());
}

TEST_CASE("a changed frame is caught by the content hash", "[store][faults]") {
  const std::string path = DatabaseWithFrames(2);
  ExecSql(path, "UPDATE frames SET pixel_count = pixel_count + 1 WHERE frame_index = 3");
  Result<VerifyReport> report = VerifyDatabase(path);
  REQUIRE(report.ok());
  REQUIRE_FALSE(report->problems.empty());
  CHECK_THAT(report->problems[0], Catch::Contains("content hash mismatch"));
  CHECK_FALSE(LoadMotionDatabase(path, {nullptr, true, true}).ok());
}

TEST_CASE("a projection BLOB of the wrong size is Corruption naming the file, motion and frame", "[store][faults]") {
  // x'' (empty, not NULL), one value short, one value too many, an odd byte count.
  for (const char* blob : {"x''", "randomblob(30)", "randomblob(34)", "randomblob(33)"}) {
    INFO("projection = " << blob);
    const std::string path = DatabaseWithFrames(2);
    Result<MotionDatabase> before = LoadMotionDatabase(path);
    REQUIRE(before.ok());
    REQUIRE(before->motions.size() == 2);
    REQUIRE(before->motions[1].name == "m1");
    const std::string uuid = before->motions[1].uuid;
    ExecSql(path,
            std::string("UPDATE frames SET projection = ") + blob +
                " WHERE frame_index = 7 AND motion_id = (SELECT id FROM motions WHERE name = 'm1')",
            1);
    ExpectFailure(path, StatusCode::kCorruption);
    Result<MotionDatabase> r = LoadMotionDatabase(path);
    CHECK_THAT(r.status().message(), Catch::Contains("motion " + uuid + " frame 7") && Catch::Contains("projection"));
    Result<VerifyReport> report = VerifyDatabase(path);
    CHECK((!report.ok() || !report->problems.empty()));
  }
}

TEST_CASE("a projection BLOB of the right size loads, and NULL is none", "[store][faults]") {
  const std::string path = DatabaseWithFrames(1);
  ExecSql(path, "UPDATE frames SET projection = randomblob(64) WHERE frame_index = 7");
  Result<MotionDatabase> r = LoadMotionDatabase(path);  // hashes not checked: only the decoding
  REQUIRE(r.ok());
  CHECK(r->motions[0].frames[7].projection.size() == kProjectionValues);
  CHECK(r->motions[0].frames[6].projection.empty());
  // The content hash covers it: the file's stored hash no longer matches.
  CHECK_FALSE(LoadMotionDatabase(path, {nullptr, true, true}).ok());
}

TEST_CASE("SQLite's out-of-space and OS errors carry the system's reason", "[store][faults]") {
  CHECK_THAT(SqliteError(SQLITE_FULL, "x.db", "cannot insert", nullptr).message(),
             Catch::Contains("x.db: cannot insert: ") && Catch::Contains("no space left on device"));
  CHECK_THAT(SqliteError(SQLITE_IOERR_FSYNC, "x.db", "cannot commit", nullptr, ENOSPC).message(),
             Catch::EndsWith(std::string("(") + std::strerror(ENOSPC) + ")"));
  CHECK_THAT(SqliteError(SQLITE_CONSTRAINT, "x.db", "cannot insert", "UNIQUE", ENOSPC).message(),
             Catch::EndsWith("UNIQUE"));
}

TEST_CASE("a folder given as a database is called a folder", "[store][faults]") {
  namespace fs = std::filesystem;
  const std::string dir = testing::MakeTempDir();
  const std::string sub = dir + "/sub";
  fs::create_directory(sub);
  const std::string db = testing::WriteDatabase(dir + "/m1.db", {testing::MakeMotion("m", 3, 1)});
  const std::string expected = sub + ": is a folder, not a database file";
  CHECK(LoadMotionDatabase(sub).status().message() == expected);
  CHECK(VerifyDatabase(sub).status().message() == expected);
  CHECK(MergeDatabases(db, sub).status().message() == expected);
  CHECK(MergeDatabases(sub, db).status().message() == expected);
  CHECK(LoadMotionDatabase(sub).status().code() == StatusCode::kInvalidArgument);
  CHECK(fs::is_empty(sub));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);  // no lock file left
}

}  // namespace
}  // namespace depthcap
