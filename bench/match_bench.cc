// DTW 1-NN per query: full (eq. 8, no band), banded (every band cell), pruned (LB_Kim,
// LB_Keogh, early abandoning, cell pruning) with and without the band; and the FLANN
// frame index against brute force at 10^4, 10^5 and 10^6 frames made from real MSR
// descriptors plus noise (random walks when ../shared/data is absent).
// Counters: cells = DTW cells computed per query; recall = share of the true 8
// nearest frames the index returns.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/dtw.h"
#include "lib/match/frame_index.h"
#include "lib/segment/segment.h"

using namespace depthcap;

namespace {

constexpr size_t kDim = 16;

// Descriptors of a few real sequences (paper parameters), one vector per frame.
std::vector<std::vector<uint16_t>> RealDescriptors() {
  std::vector<std::vector<uint16_t>> out;
  const char* env = std::getenv("DEPTHCAP_SHARED_DATA");
  const std::string dir = (env ? std::string(env) : std::string(DEPTHCAP_SOURCE_DIR) + "/../shared/data") + "/msr-action3d";
  Result<std::vector<MsrSequence>> seqs = ListMsrSequences(dir);
  if (!seqs.ok()) return out;
  for (size_t i = 0; i < seqs->size(); i += 37) {
    Result<DepthSequence> d = ReadMsrDepth((*seqs)[i].depth_path);
    if (!d.ok()) continue;
    for (const DepthFrame& f : d->frames) {
      Result<Segmentation> s = SegmentPerson(f);
      if (!s.ok()) continue;
      Result<Descriptor> fd = DescribeMask(s->mask, {128, static_cast<int>(kDim), false});
      if (fd.ok()) out.push_back(fd->values);
    }
  }
  return out;
}

const std::vector<std::vector<uint16_t>>& Seeds() {
  static const std::vector<std::vector<uint16_t>> seeds = [] {
    std::vector<std::vector<uint16_t>> s = RealDescriptors();
    std::mt19937 rng(1);
    while (s.size() < 200) {  // no data: random walks
      std::vector<uint16_t> v(kDim);
      for (uint16_t& x : v) x = static_cast<uint16_t>(rng() % 20000);
      s.push_back(v);
    }
    return s;
  }();
  return seeds;
}

std::vector<uint16_t> NoisyFrames(size_t count, uint32_t seed, int noise) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> n(-noise, noise);
  const auto& seeds = Seeds();
  std::vector<uint16_t> out(count * kDim);
  for (size_t i = 0; i < count; ++i) {
    const std::vector<uint16_t>& s = seeds[rng() % seeds.size()];
    for (size_t d = 0; d < kDim; ++d) out[i * kDim + d] = static_cast<uint16_t>(std::clamp(s[d] + n(rng), 0, 65535));
  }
  return out;
}

// Database of 200 sequences of 40 frames: runs of consecutive real frames plus noise.
struct SequenceSet {
  std::vector<std::vector<uint16_t>> data;
  std::vector<SequenceView> views;
};

std::vector<uint16_t> RealRun(std::mt19937& rng, size_t length, int noise) {
  const auto& seeds = Seeds();
  std::uniform_int_distribution<int> n(-noise, noise);
  const size_t start = rng() % (seeds.size() - length);
  std::vector<uint16_t> out;
  for (size_t i = 0; i < length; ++i) {
    for (uint16_t v : seeds[start + i]) out.push_back(static_cast<uint16_t>(std::clamp(v + n(rng), 0, 65535)));
  }
  return out;
}

const SequenceSet& Database() {
  static const SequenceSet set = [] {
    SequenceSet s;
    std::mt19937 rng(2);
    for (int k = 0; k < 200; ++k) s.data.push_back(RealRun(rng, 40, 300));
    for (const auto& d : s.data) s.views.push_back({d.data(), d.size() / kDim, kDim});
    return s;
  }();
  return set;
}

void BM_Dtw1NN(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));  // 0 full, 1 banded, 2 pruned, 3 pruned+band
  const int band = mode == 1 || mode == 3 ? 4 : kNoBand;
  const SequenceSet& db = Database();
  std::mt19937 rng(3);
  std::vector<std::vector<uint16_t>> queries;
  for (int q = 0; q < 16; ++q) queries.push_back(RealRun(rng, 40, 600));
  DtwWorkspace ws;
  uint64_t cells = 0, runs = 0;
  size_t q = 0;
  for (auto _ : state) {
    const SequenceView query{queries[q].data(), 40, kDim};
    q = (q + 1) % queries.size();
    if (mode <= 1) {
      uint64_t best = kDtwInfinity;
      for (const SequenceView& c : db.views) {
        DtwStats st;
        const uint64_t d = mode == 0 ? FullDtw(query, c) : PrunedDtw(query, c, band, kDtwInfinity, &ws, &st);
        cells += mode == 0 ? query.length * c.length : st.cells;
        best = std::min(best, d);
      }
      benchmark::DoNotOptimize(best);
    } else {
      DtwStats st;
      uint64_t d = 0;
      benchmark::DoNotOptimize(NearestByDtw(query, db.views, band, &d, &ws, &st));
      cells += st.cells;
    }
    ++runs;
  }
  state.counters["cells"] = static_cast<double>(cells) / static_cast<double>(runs);
  state.SetLabel(mode == 0 ? "full" : mode == 1 ? "banded r=4" : mode == 2 ? "pruned" : "pruned r=4");
}
BENCHMARK(BM_Dtw1NN)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

struct IndexFixture {
  std::vector<uint16_t> points;
  FrameIndex index;
};

IndexFixture& Fixture(size_t count) {
  static std::vector<std::pair<size_t, IndexFixture*>> built;
  for (auto& b : built) {
    if (b.first == count) return *b.second;
  }
  auto* f = new IndexFixture;
  f->points = NoisyFrames(count, 4, 1500);
  f->index.Build(f->points.data(), count, kDim, {4, 128, 1});
  built.emplace_back(count, f);
  return *f;
}

void BM_IndexKnn(benchmark::State& state) {
  const size_t count = static_cast<size_t>(state.range(0));
  const bool brute = state.range(1) != 0;
  IndexFixture& f = Fixture(count);
  const std::vector<uint16_t> queries = NoisyFrames(64, 5, 1500);
  uint32_t idx[8], truth[8];
  uint64_t dist[8];
  size_t q = 0, hits = 0, total = 0;
  for (auto _ : state) {
    const uint16_t* query = queries.data() + q * kDim;
    q = (q + 1) % 64;
    if (brute) benchmark::DoNotOptimize(BruteForceKnn(f.points.data(), count, kDim, query, 8, idx, dist));
    else benchmark::DoNotOptimize(f.index.Knn(query, 8, idx, dist));
  }
  if (!brute) {
    for (size_t k = 0; k < 64; ++k) {
      const uint16_t* query = queries.data() + k * kDim;
      const size_t got = f.index.Knn(query, 8, idx, dist);
      BruteForceKnn(f.points.data(), count, kDim, query, 8, truth, dist);
      const std::set<uint32_t> t(truth, truth + 8);
      for (size_t r = 0; r < got; ++r) hits += t.count(idx[r]);
      total += 8;
    }
    state.counters["recall"] = static_cast<double>(hits) / static_cast<double>(total);
  }
  state.SetLabel(brute ? "brute force" : "FLANN 4 trees, 128 checks");
}
BENCHMARK(BM_IndexKnn)->ArgsProduct({{10000, 100000, 1000000}, {0, 1}})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
