#include <catch2/catch.hpp>

#include <sqlite3.h>

#include <filesystem>

#include "lib/descriptor/projection.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/text_format.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

namespace depthcap {
namespace {

using testing::MakeMotion;

std::string Build(const std::string& dir, const std::string& name, const std::vector<Motion>& motions) {
  return testing::WriteDatabase(dir + "/" + name, motions);
}

TEST_CASE("merge: union by UUID, the newer revision wins, idempotent", "[store][merge]") {
  const std::string dir = testing::MakeTempDir();
  const Motion shared = MakeMotion("shared", 3, 1);
  Motion newer = MakeMotion("shared", 4, 9);
  newer.uuid = shared.uuid;
  newer.revision = 2;
  const std::string dst = Build(dir, "dst.db", {shared, MakeMotion("only_dst", 2, 2)});
  const std::string src = Build(dir, "src.db", {newer, MakeMotion("only_src", 2, 3)});
  Result<MergeReport> r = MergeDatabases(dst, src);
  REQUIRE(r.ok());
  CHECK(r->added == 1);
  CHECK(r->replaced == 1);
  Result<MotionDatabase> db = LoadMotionDatabase(dst, {nullptr, true, true});
  REQUIRE(db.ok());
  CHECK(db->motions.size() == 3);
  for (const Motion& m : db->motions) {
    if (m.uuid == shared.uuid) CHECK(m.frames.size() == 4);
  }
  const auto mtime = std::filesystem::last_write_time(dst);
  Result<MergeReport> again = MergeDatabases(dst, src);
  REQUIRE(again.ok());
  CHECK(again->added + again->replaced == 0);
  CHECK(std::filesystem::last_write_time(dst) == mtime);
  // Merging the older one back changes nothing either.
  const std::string old = Build(dir, "old.db", {shared});
  REQUIRE(MergeDatabases(dst, old).ok());
  CHECK(LoadMotionDatabase(dst)->identity == db->identity);
}

TEST_CASE("merge: the same revision with other content is a conflict, not unchanged", "[store][merge]") {
  const std::string dir = testing::MakeTempDir();
  const Motion mine = MakeMotion("shared", 3, 1);
  Motion theirs = MakeMotion("shared", 3, 2);  // other frames, same UUID and revision
  theirs.uuid = mine.uuid;
  REQUIRE(theirs.content_hash != mine.content_hash);
  const Motion same = MakeMotion("same", 2, 5);
  const std::string dst = Build(dir, "dst.db", {mine, same});
  const std::string src = Build(dir, "src.db", {theirs, same});
  Result<MergeReport> r = MergeDatabases(dst, src);
  REQUIRE(r.ok());
  CHECK(r->added == 0);
  CHECK(r->replaced == 0);
  CHECK(r->unchanged == 1);
  REQUIRE(r->conflicts.size() == 1);
  CHECK(r->conflicts[0] == mine.uuid + " (shared)");
  Result<MotionDatabase> after = LoadMotionDatabase(dst);
  REQUIRE(after.ok());
  for (const Motion& m : after->motions) {
    if (m.uuid == mine.uuid) CHECK(m.content_hash == mine.content_hash);  // the destination's is kept
  }
}

TEST_CASE("export and import round-trip exactly", "[store][export]") {
  const std::string dir = testing::MakeTempDir();
  Motion odd = MakeMotion("name with spaces %", 3, 5);
  odd.action = "";
  const std::string src = Build(dir, "src.db", {odd, MakeMotion("b", 2, 6)});
  Result<MotionDatabase> db = LoadMotionDatabase(src);
  REQUIRE(db.ok());
  const std::string text = ExportText(db->params, db->motions);
  Result<ImportedMotions> parsed = ParseExportText(text, "export.txt");
  REQUIRE(parsed.ok());
  REQUIRE(parsed->motions.size() == 2);
  CHECK(parsed->motions[0].name == odd.name);
  CHECK(parsed->motions[0].action.empty());
  REQUIRE(MergeMotions(dir + "/copy.db", parsed->params, parsed->motions).ok());
  CHECK(LoadMotionDatabase(dir + "/copy.db")->identity == db->identity);
}

TEST_CASE("export and import keep the live skeleton, and only where there is one", "[store][export]") {
  Motion live = MakeMotion("with_live", 2, 7);
  live.frames[1].has_live = true;
  live.frames[1].live[Joint::kLeftFoot].position = {-1.5f, 2.25f, 3000.125f};
  live.frames[1].live[Joint::kLeftFoot].confidence = 0.5f;
  live.content_hash = ContentHash(live.frames);
  const std::string text = ExportText(DescriptorParams{}, {live});
  CHECK(text.find(" live ") != std::string::npos);
  Result<ImportedMotions> parsed = ParseExportText(text, "export.txt");
  REQUIRE(parsed.ok());
  const Motion& got = parsed->motions[0];
  CHECK_FALSE(got.frames[0].has_live);
  REQUIRE(got.frames[1].has_live);
  CHECK(got.frames[1].live[Joint::kLeftFoot].position.z == 3000.125f);
  CHECK(got.content_hash == live.content_hash);
  std::string bad = text;
  bad.replace(bad.find(" live "), 6, " lime ");
  CHECK_FALSE(ParseExportText(bad, "export.txt").ok());
}

TEST_CASE("export and import keep the projection, with and without a live skeleton, through a file",
          "[store][export]") {
  const std::string dir = testing::MakeTempDir();
  Motion m = MakeMotion("with_projection", 4, 8);
  for (size_t i : {size_t{1}, size_t{2}}) {
    m.frames[i].projection.resize(kProjectionValues);
    for (size_t k = 0; k < kProjectionValues; ++k) m.frames[i].projection[k] = static_cast<uint16_t>(65535 - 3 * k - i);
  }
  m.frames[2].has_live = true;  // frame 2: "live ... projection ..."
  m.frames[2].live[Joint::kHead].position = {1.0f, 2.0f, 3.0f};
  m.content_hash = ContentHash(m.frames);
  const std::string src = Build(dir, "src.db", {m, MakeMotion("plain", 2, 9)});
  Result<MotionDatabase> db = LoadMotionDatabase(src, {nullptr, true, true});
  REQUIRE(db.ok());
  const std::string text = ExportText(db->params, db->motions);
  CHECK(text.find(" projection 65534 ") != std::string::npos);
  CHECK(text.find(" projection 65533 ") != std::string::npos);
  Result<ImportedMotions> parsed = ParseExportText(text, "export.txt");
  REQUIRE(parsed.ok());
  REQUIRE(parsed->motions.size() == 2);
  const Motion& got = parsed->motions[0];
  for (size_t i = 0; i < 4; ++i) CHECK(got.frames[i].projection == m.frames[i].projection);
  CHECK(got.frames[2].has_live);
  CHECK_FALSE(got.frames[1].has_live);
  CHECK(got.content_hash == m.content_hash);
  for (const MotionFrame& f : parsed->motions[1].frames) CHECK(f.projection.empty());
  REQUIRE(MergeMotions(dir + "/copy.db", parsed->params, parsed->motions).ok());
  Result<MotionDatabase> copy = LoadMotionDatabase(dir + "/copy.db", {nullptr, true, true});
  REQUIRE(copy.ok());
  CHECK(copy->identity == db->identity);
  CHECK(copy->motions[0].frames[1].projection == m.frames[1].projection);
  // A projection of 15 values, or "projection" before "live", is a bad frame line.
  std::string short_line = text;
  const size_t at = short_line.find(" projection 65534 ");
  short_line.erase(at + 11, 6);  // drops "65534 "
  CHECK_FALSE(ParseExportText(short_line, "short.txt").ok());
  std::string swapped = ExportText(db->params, db->motions);
  const size_t live_at = swapped.find(" live "), proj_at = swapped.find(" projection 65533 ");
  REQUIRE(live_at < proj_at);
  const size_t line_end = swapped.find('\n', proj_at);
  const std::string live_part = swapped.substr(live_at, proj_at - live_at);
  const std::string proj_part = swapped.substr(proj_at, line_end - proj_at);
  swapped.replace(live_at, line_end - live_at, proj_part + live_part);
  CHECK_FALSE(ParseExportText(swapped, "swapped.txt").ok());
}

TEST_CASE("import refuses truncated and altered export files", "[store][export]") {
  const std::string text = ExportText(DescriptorParams{}, {MakeMotion("a", 3, 1)});
  Result<ImportedMotions> cut = ParseExportText(text.substr(0, text.size() / 2), "cut.txt");
  REQUIRE_FALSE(cut.ok());
  CHECK_THAT(cut.status().message(), Catch::Contains("cut.txt"));
  std::string altered = text;
  const size_t at = altered.find("frame 1 ") + 8;
  altered[at] = altered[at] == '9' ? '8' : '9';
  Result<ImportedMotions> bad = ParseExportText(altered, "altered.txt");
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.status().message(), Catch::Contains("content hash mismatch"));
}

// The export `text` with field `field` (0 = "motion") of its motion line replaced.
std::string WithMotionField(const std::string& text, size_t field, const std::string& value) {
  const size_t line = text.find("\nmotion ") + 1;
  size_t begin = line;
  for (size_t i = 0; i < field; ++i) begin = text.find(' ', begin) + 1;
  const size_t end = text.find(' ', begin);
  return text.substr(0, begin) + value + text.substr(end);
}

TEST_CASE("import refuses revisions and rates out of range, and numbers that are not finite", "[store][export]") {
  const std::string text = ExportText(DescriptorParams{}, {MakeMotion("a", 3, 1)});
  REQUIRE(ParseExportText(WithMotionField(text, 2, "4611686018427387904"), "max.txt").ok());  // 2^62
  REQUIRE(ParseExportText(WithMotionField(text, 3, "15"), "fps.txt").ok());
  const std::vector<std::pair<size_t, std::string>> bad = {{2, "99999999999999999999"},
                                                           {2, "4611686018427387905"},
                                                           {2, "0"},  // revision
                                                           {3, "nan"},
                                                           {3, "-5"},
                                                           {3, "0"},
                                                           {3, "inf"}};  // fps
  for (const auto& [field, value] : bad) {
    Result<ImportedMotions> r = ParseExportText(WithMotionField(text, field, value), "bad.txt");
    INFO(field << " = " << value);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == StatusCode::kCorruption);
    CHECK_THAT(r.status().message(), Catch::Contains("bad.txt:") && Catch::Contains("bad motion line"));
  }
  std::string nan_joint = text;
  const size_t frame = nan_joint.find("\nframe ") + 1;
  size_t at = frame;
  const int descriptor_values = DescriptorParams{}.coefficients;
  for (int i = 0; i < 2 + descriptor_values; ++i) at = nan_joint.find(' ', at) + 1;  // "frame", index, values
  nan_joint.replace(at, nan_joint.find(' ', at) - at, "nan");
  Result<ImportedMotions> r = ParseExportText(nan_joint, "joint.txt");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.status().message(), Catch::Contains("joint.txt:") && Catch::Contains("bad frame line"));
}

TEST_CASE("a snapshot is consistent while a reader holds the database open", "[store][snapshot]") {
  const std::string dir = testing::MakeTempDir();
  const std::string path = Build(dir, "live.db", {MakeMotion("a", 20, 1), MakeMotion("b", 20, 2)});
  sqlite3* reader = nullptr;
  REQUIRE(sqlite3_open_v2(path.c_str(), &reader, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK);
  REQUIRE(sqlite3_exec(reader, "BEGIN; SELECT count(*) FROM frames;", nullptr, nullptr, nullptr) == SQLITE_OK);
  REQUIRE(SnapshotDatabase(path, dir + "/snap.db").ok());
  sqlite3_exec(reader, "COMMIT", nullptr, nullptr, nullptr);
  sqlite3_close(reader);
  Result<VerifyReport> report = VerifyDatabase(dir + "/snap.db");
  REQUIRE(report.ok());
  CHECK(report->problems.empty());
  CHECK(report->frames == 40);
  CHECK(report->identity == LoadMotionDatabase(path)->identity);
  CHECK_FALSE(SnapshotDatabase(path, path).ok());
}

}  // namespace
}  // namespace depthcap
