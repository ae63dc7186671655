// LoadMotionDatabase on generated databases of 10^4 and 10^5 frames (100-frame
// motions, K = 16), with and without recomputing the content hashes and the identity
// (what depthcapd does); SQLite's quick_check and integrity_check alone; and the
// check every write makes first (CheckBeforeWrite = VerifyDatabase).
#include <benchmark/benchmark.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "lib/store/load.h"
#include "lib/store/verify.h"
#include "lib/store/write.h"

namespace depthcap {
namespace {

Motion GeneratedMotion(int index, int frames) {
  Motion m;
  m.uuid = NewUuid();
  m.name = "motion_" + std::to_string(index);
  m.action = "generated";
  m.fps = 30;
  m.created_at = UtcNowIso8601();
  for (int i = 0; i < frames; ++i) {
    MotionFrame f;
    f.frame_index = static_cast<uint32_t>(i);
    for (int k = 0; k < 16; ++k)
      f.descriptor.values.push_back(static_cast<uint16_t>((index * 977 + i * 13 + k) & 0xffff));
    for (JointState& j : f.skeleton.joints) j.position = {static_cast<float>(i), static_cast<float>(index % 50), 2000};
    f.stats.pixel_count = 5000;
    m.frames.push_back(f);
  }
  m.content_hash = ContentHash(m.frames);
  return m;
}

const std::string& DatabaseOf(int frames) {
  static std::string paths[2];
  std::string& path = paths[frames > 10000 ? 1 : 0];
  if (!path.empty()) return path;
  path = (std::filesystem::temp_directory_path() /
          ("depthcap_store_bench_" + std::to_string(getpid()) + "_" + std::to_string(frames) + ".db"))
             .string();
  auto editor = DatabaseEditor::BeginNew(path, DescriptorParams{});
  if (!editor.ok()) return path;
  for (int i = 0; i < frames / 100; ++i) (void)(*editor)->PutMotion(GeneratedMotion(i, 100));
  (void)(*editor)->Commit();
  return path;
}

void BM_LoadDatabase(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  LoadOptions options;
  options.verify_hashes = state.range(1) != 0;
  options.verify_identity = state.range(2) != 0;
  const std::string& path = DatabaseOf(frames);
  for (auto _ : state) {
    Result<MotionDatabase> db = LoadMotionDatabase(path, options);
    if (!db.ok() || db->frame_count() != static_cast<size_t>(frames)) {
      state.SkipWithError(db.ok() ? "wrong frame count" : db.status().ToString().c_str());
      break;
    }
    benchmark::DoNotOptimize(db->motions.data());
  }
  state.counters["frames"] = frames;
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.SetItemsProcessed(state.iterations() * frames);
}
// Args: frames, hashes, identity.
BENCHMARK(BM_LoadDatabase)
    ->Args({10000, 0, 0})
    ->Args({10000, 1, 0})
    ->Args({10000, 1, 1})
    ->Args({100000, 0, 0})
    ->Args({100000, 1, 0})
    ->Args({100000, 1, 1})
    ->Unit(benchmark::kMillisecond);

// The identity check alone (what verify_identity adds to a load): DatabaseIdentity
// over the motion headers, 100 and 1000 motions (10^4 and 10^5 frames here).
void BM_DatabaseIdentity(benchmark::State& state) {
  std::vector<Motion> motions;
  for (int i = 0; i < state.range(0); ++i) motions.push_back(GeneratedMotion(i, 0));
  for (auto _ : state) benchmark::DoNotOptimize(DatabaseIdentity(DescriptorParams{}, motions));
  state.counters["motions"] = static_cast<double>(motions.size());
}
BENCHMARK(BM_DatabaseIdentity)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// PRAGMA quick_check (range 1 = 0) or integrity_check (1) on the whole file.
void BM_SqliteCheck(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const char* pragma = state.range(1) != 0 ? "PRAGMA integrity_check" : "PRAGMA quick_check";
  const std::string& path = DatabaseOf(frames);
  for (auto _ : state) {
    sqlite3* db = nullptr;
    sqlite3_stmt* stmt = nullptr;
    const bool ran = sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK &&
                     sqlite3_prepare_v2(db, pragma, -1, &stmt, nullptr) == SQLITE_OK &&
                     sqlite3_step(stmt) == SQLITE_ROW;
    const bool sound = ran && std::string(reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0))) == "ok";
    sqlite3_finalize(stmt);
    sqlite3_close(db);
    if (!sound) {
      state.SkipWithError("the check did not answer ok");
      break;
    }
  }
  state.counters["frames"] = frames;
}
BENCHMARK(BM_SqliteCheck)
    ->Args({10000, 0})
    ->Args({10000, 1})
    ->Args({100000, 0})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond);

void BM_CheckBeforeWrite(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const std::string& path = DatabaseOf(frames);
  for (auto _ : state) {
    if (Status s = CheckBeforeWrite(path); !s.ok()) {
      state.SkipWithError(s.ToString().c_str());
      break;
    }
  }
  state.counters["frames"] = frames;
}
BENCHMARK(BM_CheckBeforeWrite)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace depthcap

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  for (int frames : {10000, 100000}) std::remove(depthcap::DatabaseOf(frames).c_str());
  return 0;
}
