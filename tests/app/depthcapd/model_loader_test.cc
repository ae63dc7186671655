// DatabaseModelLoader on real SQLite files: it loads what `depthcap db verify`
// accepts and refuses an identity that the content does not give (a zeroed one in
// meta, or a motion's UUID changed after the identity was written), so the daemon
// never publishes an identity other than the one its motions have.
#include <catch2/catch.hpp>

#include <chrono>
#include <optional>
#include <thread>

#include "app/depthcapd/model_loader.h"
#include "lib/store/codec.h"
#include "lib/store/load.h"
#include "lib/store/maintain.h"
#include "lib/store/write.h"
#include "tests/support/mat_writer.h"
#include "tests/support/motion_db.h"
#include "tests/support/motions.h"

using namespace depthcap;
using namespace depthcap::daemon;

namespace {

std::string TwoMotionDatabase() {
  return testing::WriteDatabase(testing::MakeTempDir() + "/motions.db",
                                {testing::MakeMotion("a", 6, 1), testing::MakeMotion("b", 6, 2)});
}

// The loader's refusal of the database at `path` after `sql` changed one frame row: a
// Corruption status.
Status RefusalAfter(const std::string& path, const std::string& sql) {
  testing::ExecSql(path, sql, 1);
  ModelResult model = DatabaseModelLoader(path, ModelOptions{})();
  REQUIRE_FALSE(model.ok());
  CHECK(model.status().code() == StatusCode::kCorruption);
  return model.status();
}

std::string ComputedIdentity(const std::string& path) {
  Result<MotionDatabase> db = LoadMotionDatabase(path);
  REQUIRE(db.ok());
  return DatabaseIdentity(db->params, db->motions);
}

}  // namespace

TEST_CASE("the daemon's loader publishes the identity its motions give", "[daemon][loader]") {
  const std::string path = TwoMotionDatabase();
  ModelResult model = DatabaseModelLoader(path, ModelOptions{})();
  REQUIRE(model.ok());
  CHECK((*model)->identity() == ComputedIdentity(path));
  CHECK((*model)->database().motions.size() == 2);
}

TEST_CASE("the daemon's loader refuses a zeroed identity, as verify does", "[daemon][loader]") {
  const std::string path = TwoMotionDatabase();
  const std::string computed = ComputedIdentity(path);
  testing::ExecSql(path, "UPDATE meta SET value = '0000000000000000' WHERE key = 'identity'");
  REQUIRE_FALSE(VerifyDatabase(path)->problems.empty());
  ModelResult model = DatabaseModelLoader(path, ModelOptions{})();
  REQUIRE_FALSE(model.ok());
  CHECK(model.status().code() == StatusCode::kCorruption);
  CHECK_THAT(model.status().message(),
             Catch::Contains(path) && Catch::Contains("identity 0000000000000000 in meta, content gives " + computed));
}

TEST_CASE("the daemon's loader refuses a motion UUID changed under the stored identity", "[daemon][loader]") {
  const std::string path = TwoMotionDatabase();
  const std::string stored = ComputedIdentity(path);
  testing::ExecSql(path, "UPDATE motions SET uuid = '00000000-0000-4000-8000-000000000000' WHERE id = 1");
  const std::string computed = ComputedIdentity(path);
  REQUIRE(computed != stored);
  ModelResult model = DatabaseModelLoader(path, ModelOptions{})();
  REQUIRE_FALSE(model.ok());
  CHECK_THAT(model.status().message(), Catch::Contains("identity " + stored + " in meta, content gives " + computed));
  // A reload through the loader reports the failure (the service then keeps its model).
  ModelLoader loader(DatabaseModelLoader(path, ModelOptions{}),
                     DatabaseOnlyReload(DatabaseModelLoader(path, ModelOptions{})));
  REQUIRE(loader.Begin());
  std::optional<ReloadResult> done;
  for (int guard = 0; !done && guard < 5000; ++guard) {
    done = loader.Poll();
    if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  REQUIRE(done.has_value());
  CHECK_FALSE(done->ok());
}

// What a load refuses beyond the identity: every frame's bytes are hashed again (the
// decoding copies no BLOB and hashes whole arrays, so this checks that the speed did
// not cost the check), and a BLOB of the wrong size is named with its motion and frame.
TEST_CASE("the daemon's loader refuses a frame changed under its content hash", "[daemon][loader]") {
  const std::string path = TwoMotionDatabase();
  // One byte of one joint of frame 4 of motion "b": sizes and the identity unchanged,
  // so only the recomputed content hash can tell.
  const Status refused =
      RefusalAfter(path,
                   "UPDATE frames SET skeleton = substr(skeleton, 1, 100) || x'7f' || substr(skeleton, 102) "
                   "WHERE frame_index = 4 AND motion_id = (SELECT id FROM motions WHERE name = 'b')");
  CHECK_THAT(refused.message(),
             Catch::Contains(path) && Catch::Contains("motion b (") && Catch::Contains("content hash mismatch"));
}

TEST_CASE("the daemon's loader refuses a frame BLOB of the wrong size, naming motion and frame", "[daemon][loader]") {
  const std::string path = TwoMotionDatabase();
  Result<MotionDatabase> before = LoadMotionDatabase(path);
  REQUIRE(before.ok());
  const std::string uuid = before->motions[0].uuid;
  const Status live = RefusalAfter(path,
                                   "UPDATE frames SET live_skeleton = randomblob(359) "
                                   "WHERE frame_index = 2 AND motion_id = (SELECT id FROM motions WHERE name = 'a')");
  CHECK_THAT(live.message(), Catch::Contains(path + ": motion " + uuid + " frame 2: bad live_skeleton BLOB"));
  const std::string other = TwoMotionDatabase();
  Result<MotionDatabase> other_db = LoadMotionDatabase(other);
  REQUIRE(other_db.ok());
  const std::string other_uuid = other_db->motions[0].uuid;
  const Status projection =
      RefusalAfter(other,
                   "UPDATE frames SET projection = randomblob(10) "
                   "WHERE frame_index = 3 AND motion_id = (SELECT id FROM motions WHERE name = 'a')");
  CHECK_THAT(projection.message(),
             Catch::Contains(other + ": motion " + other_uuid + " frame 3: bad projection BLOB (10 bytes, not " +
                             std::to_string(kProjectionBlobBytes) + ")"));
}
