// The daemon's database load in parts, on a real database file: LoadMotionDatabase as
// depthcapd calls it (quick_check, every frame decoded, every content hash and the
// identity recomputed), without the hashes, without quick_check; the content hashes
// alone (ContentHash over the loaded frames, with the SHA extensions when the CPU has
// them and with the portable code); MatchingModel::Build (features + FLANN index) and
// the index alone.
//
//   DEPTHCAP_LOAD_DB=load-100k.db build/bench/depthcap_load_bench
//
// (a 10^5-frame database: tools/make-load-db, docs/daemon.md "The database load").
// Without DEPTHCAP_LOAD_DB every case reports an error and measures nothing.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "lib/pipeline/matching_model.h"
#include "lib/store/load.h"
#include "lib/store/sha256.h"

namespace depthcap {
namespace {

const char* DatabasePath() { return std::getenv("DEPTHCAP_LOAD_DB"); }

// The daemon's model options with the default configuration (features = body).
ModelOptions DaemonModel() {
  ModelOptions m;
  m.features = MatchingFeatureSpec();
  return m;
}

// The daemon's options (app/depthcapd/model_loader.cc).
LoadOptions DaemonOptions() {
  LoadOptions o;
  o.verify_hashes = true;
  o.verify_identity = true;
  return o;
}

// The database loaded once, for the cases that start from it.
const MotionDatabase* Loaded() {
  static const Result<MotionDatabase> db =
      DatabasePath() ? LoadMotionDatabase(DatabasePath()) : Result<MotionDatabase>(Status::NotFound("no database"));
  return db.ok() ? &*db : nullptr;
}

bool Skip(benchmark::State& state) {
  if (Loaded() != nullptr) return false;
  state.SkipWithError("set DEPTHCAP_LOAD_DB to a database file");
  return true;
}

// Args: verify_hashes, quick_check.
void BM_Load(benchmark::State& state) {
  if (Skip(state)) return;
  LoadOptions options = DaemonOptions();
  options.verify_hashes = state.range(0) != 0;
  options.quick_check = state.range(1) != 0;
  for (auto _ : state) {
    Result<MotionDatabase> db = LoadMotionDatabase(DatabasePath(), options);
    if (!db.ok()) {
      state.SkipWithError(db.status().ToString().c_str());
      break;
    }
    benchmark::DoNotOptimize(db->motions.data());
  }
  state.counters["frames"] = static_cast<double>(Loaded()->frame_count());
}
BENCHMARK(BM_Load)->Args({1, 1})->Args({0, 1})->Args({1, 0})->Args({0, 0})->Unit(benchmark::kMillisecond);

// ContentHash of every motion; arg 1: the portable SHA-256 (as on a CPU without the
// SHA extensions), 0: the best this CPU has.
void BM_ContentHashes(benchmark::State& state) {
  if (Skip(state)) return;
  const Sha256Code code = state.range(0) != 0 ? Sha256Code::kPortable : Sha256Code::kBest;
  for (auto _ : state) {
    for (const Motion& m : Loaded()->motions) benchmark::DoNotOptimize(ContentHash(m.frames, code));
  }
  state.counters["hardware"] = code == Sha256Code::kBest && Sha256HasHardware() ? 1 : 0;
}
BENCHMARK(BM_ContentHashes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_BuildModel(benchmark::State& state) {
  if (Skip(state)) return;
  for (auto _ : state) {
    std::shared_ptr<const MatchingModel> model = MatchingModel::Build(*Loaded(), DaemonModel());
    benchmark::DoNotOptimize(model.get());
  }
}
BENCHMARK(BM_BuildModel)->Unit(benchmark::kMillisecond);

void BM_BuildIndex(benchmark::State& state) {
  if (Skip(state)) return;
  const FeatureDatabase features = FeaturesOf(*Loaded(), DaemonModel().features);
  for (auto _ : state) {
    FrameIndex index;
    index.Build(features.values.data(), features.frame_count(), features.dim, DaemonModel().index);
    benchmark::DoNotOptimize(index.size());
  }
  state.counters["dim"] = static_cast<double>(features.dim);
}
BENCHMARK(BM_BuildIndex)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace depthcap

BENCHMARK_MAIN();
