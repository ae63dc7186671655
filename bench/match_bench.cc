// The matching engine's figures (docs/matching.md):
//
//   BM_DtwAgreement   10^5 random pairs: pruned DTW and the lower bounds against the
//                     oracle (eq. 8). Counter `mismatches` must be 0.
//   BM_Dtw1NN         1-NN over 200 database sequences per query: full (eq. 8, no
//                     band), banded (every band cell), pruned (LB_Kim, LB_Keogh both
//                     ways, early abandoning, cell pruning) without and with the band.
//                     One iteration is one query: the time column is time per query;
//                     counter `cells` = DTW cells computed per query.
//   BM_IndexKnn       FLANN frame index vs brute force at 10^4, 10^5, 10^6 database
//                     frames (time per query; `recall` = share of the true 8 nearest
//                     frames FLANN returns).
//   BM_MatcherPush    the streaming matcher at the same sizes: time per live frame,
//                     `cells` per live frame.
//
// Real data: the database and queries are runs of consecutive real per-frame
// descriptors (MSR Action3D through SegmentPerson and the paper's descriptor, 16
// values) plus uniform noise; where ../shared/data is absent (or DEPTHCAP_SHARED_DATA
// names no such folder) the real-data benchmarks are skipped with a message.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"
#include "lib/match/matcher.h"
#include "lib/segment/segment.h"

using namespace depthcap;

namespace {

constexpr size_t kDim = 16;
constexpr size_t kRun = 40;  // frames per database motion and per DTW query

// Per-frame descriptors of real sequences, one flat kDim-wide array per sequence.
struct RealData {
  std::string folder;
  std::vector<std::vector<uint16_t>> sequences;
};

const RealData& Real() {
  static const RealData data = [] {
    RealData d;
    const char* env = std::getenv("DEPTHCAP_SHARED_DATA");
    d.folder = (env ? std::string(env) : std::string(DEPTHCAP_SOURCE_DIR) + "/../shared/data") + "/msr-action3d";
    Result<std::vector<MsrSequence>> seqs = ListMsrSequences(d.folder);
    if (!seqs.ok()) return d;
    for (size_t i = 0; i < seqs->size(); i += 37) {
      Result<DepthSequence> depth = ReadMsrDepth((*seqs)[i].depth_path);
      if (!depth.ok()) continue;
      std::vector<uint16_t> frames;
      for (const DepthFrame& f : depth->frames) {
        Result<Segmentation> s = SegmentPerson(f);
        if (!s.ok()) continue;
        Result<Descriptor> fd = DescribeMask(s->mask, {128, static_cast<int>(kDim), false});
        if (fd.ok()) frames.insert(frames.end(), fd->values.begin(), fd->values.end());
      }
      if (frames.size() / kDim >= kRun) d.sequences.push_back(std::move(frames));
    }
    return d;
  }();
  return data;
}

// False (and the benchmark skipped with the reason) without real descriptors.
bool NeedReal(benchmark::State& state) {
  if (!Real().sequences.empty()) return true;
  state.SkipWithError(("no real descriptors: " + Real().folder + " is absent (set DEPTHCAP_SHARED_DATA)").c_str());
  return false;
}

// `length` consecutive frames of one real sequence, each value plus uniform noise.
std::vector<uint16_t> RealRun(std::mt19937& rng, size_t length, int noise) {
  const auto& seqs = Real().sequences;
  std::uniform_int_distribution<int> n(-noise, noise);
  const std::vector<uint16_t>& s = seqs[rng() % seqs.size()];
  const size_t frames = s.size() / kDim;
  const size_t start = frames > length ? rng() % (frames - length + 1) : 0;
  std::vector<uint16_t> out;
  for (size_t i = 0; i < length * kDim; ++i) {
    const int v = s[(start * kDim + i) % s.size()] + n(rng);
    out.push_back(static_cast<uint16_t>(std::clamp(v, 0, 65535)));
  }
  return out;
}

// ---- DTW against the oracle -------------------------------------------------------

std::vector<uint16_t> RandomValues(std::mt19937& rng, size_t count, int max_value) {
  std::uniform_int_distribution<int> value(0, max_value);
  std::vector<uint16_t> v(count);
  for (uint16_t& x : v) x = static_cast<uint16_t>(value(rng));
  return v;
}

// A smooth walk per dimension, like a descriptor coefficient over time.
std::vector<uint16_t> RandomWalk(std::mt19937& rng, size_t length, size_t dim) {
  std::uniform_int_distribution<int> start(0, 65535), step(-3000, 3000);
  std::vector<uint16_t> v(length * dim);
  for (size_t d = 0; d < dim; ++d) {
    int x = start(rng);
    for (size_t i = 0; i < length; ++i) {
      x = std::clamp(x + step(rng), 0, 65535);
      v[i * dim + d] = static_cast<uint16_t>(x);
    }
  }
  return v;
}

// Pairs as in tests/lib/match/dtw_test.cc but descriptor-sized: dim 16-30, lengths
// 20-80, a tenth degenerate (lengths 1-4, dim 1-3); values over the full range,
// narrow (0..3: many ties) or walks; band -1 (none) to 12.
void BM_DtwAgreement(benchmark::State& state) {
  const int pairs = static_cast<int>(state.range(0));
  uint64_t mismatches = 0, oracle_cells = 0, pruned_cells = 0, bounded = 0;
  for (auto _ : state) {
    std::mt19937 rng(2026);
    DtwWorkspace ws;
    for (int t = 0; t < pairs; ++t) {
      const bool tiny = rng() % 10 == 0;
      const size_t dim = tiny ? 1 + rng() % 3 : 16 + rng() % 15;
      const size_t n = tiny ? 1 + rng() % 4 : 20 + rng() % 61;
      const size_t m = tiny ? 1 + rng() % 4 : 20 + rng() % 61;
      const int kind = static_cast<int>(rng() % 3);
      const int band = static_cast<int>(rng() % 14) - 1;
      const std::vector<uint16_t> a = kind == 0   ? RandomValues(rng, n * dim, 65535)
                                      : kind == 1 ? RandomValues(rng, n * dim, 3)
                                                  : RandomWalk(rng, n, dim);
      const std::vector<uint16_t> b = kind == 0   ? RandomValues(rng, m * dim, 65535)
                                      : kind == 1 ? RandomValues(rng, m * dim, 3)
                                                  : RandomWalk(rng, m, dim);
      const SequenceView va{a.data(), n, dim}, vb{b.data(), m, dim};
      const uint64_t oracle = FullDtw(va, vb, band);
      for (size_t i = 0; i < n; ++i) {
        const ColumnRange r = BandRange(i, n, m, band);
        oracle_cells += r.hi - r.lo + 1;
      }
      DtwStats st;
      if (PrunedDtw(va, vb, band, kDtwInfinity, &ws, &st) != oracle) ++mismatches;
      if (LbKim(va, vb, band) > oracle) ++mismatches;
      if (LbKeogh(va, vb, band, &ws) > oracle) ++mismatches;
      if (LbKeoghReverse(va, vb, band, &ws) > oracle) ++mismatches;
      // Against a best-so-far at, below or above the distance: exact below it, else
      // "no better" (kDtwInfinity).
      const uint64_t bsf = oracle == 0 ? 1 : t % 3 == 0 ? oracle : oracle / 2 + rng() % oracle + 1;
      const uint64_t pruned = PrunedDtw(va, vb, band, bsf, &ws, &st);
      if (pruned != (oracle < bsf ? oracle : kDtwInfinity)) ++mismatches;
      pruned_cells += st.cells;
      ++bounded;
    }
  }
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["mismatches"] = static_cast<double>(mismatches);
  state.counters["oracle_cells/pair"] = static_cast<double>(oracle_cells) / static_cast<double>(bounded);
  state.counters["pruned_cells/pair"] = static_cast<double>(pruned_cells) / static_cast<double>(2 * bounded);
}
BENCHMARK(BM_DtwAgreement)->Arg(100000)->Iterations(1)->Unit(benchmark::kMillisecond);

// ---- DTW 1-NN: full vs banded vs pruned ------------------------------------------

struct SequenceSet {
  std::vector<std::vector<uint16_t>> data;
  std::vector<SequenceView> views;
};

const SequenceSet& Database() {
  static const SequenceSet set = [] {
    SequenceSet s;
    std::mt19937 rng(2);
    for (int k = 0; k < 200; ++k) s.data.push_back(RealRun(rng, kRun, 300));
    for (const auto& d : s.data) s.views.push_back({d.data(), d.size() / kDim, kDim});
    return s;
  }();
  return set;
}

constexpr int kBand = 4;

void BM_Dtw1NN(benchmark::State& state) {
  if (!NeedReal(state)) return;
  const int mode = static_cast<int>(state.range(0));  // 0 full, 1 banded, 2 pruned, 3 pruned + band
  const int band = mode == 1 || mode == 3 ? kBand : kNoBand;
  const SequenceSet& db = Database();
  std::mt19937 rng(3);
  std::vector<std::vector<uint16_t>> queries;
  for (int q = 0; q < 16; ++q) queries.push_back(RealRun(rng, kRun, 600));
  DtwWorkspace ws;
  uint64_t cells = 0, runs = 0;
  size_t q = 0;
  for (auto _ : state) {
    const SequenceView query{queries[q].data(), kRun, kDim};
    q = (q + 1) % queries.size();
    if (mode <= 1) {
      uint64_t best = kDtwInfinity;
      for (const SequenceView& c : db.views) {
        best = std::min(best, FullDtw(query, c, band));
        for (size_t i = 0; i < query.length; ++i) {
          const ColumnRange r = BandRange(i, query.length, c.length, band);
          cells += r.hi - r.lo + 1;
        }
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

// ---- Index and matcher at 10^4..10^6 frames ---------------------------------------

// A database of `count` frames as motions of kRun frames (real runs plus noise), and
// its FLANN index (4 trees, 128 checks: the matcher's defaults).
struct Fixture {
  FeatureDatabase db;
  FrameIndex index;
};

Fixture& FixtureOf(size_t count) {
  static std::map<size_t, std::unique_ptr<Fixture>> built;
  std::unique_ptr<Fixture>& f = built[count];
  if (f) return *f;
  f = std::make_unique<Fixture>();
  f->db.dim = kDim;
  std::mt19937 rng(4);
  for (size_t frames = 0; frames < count; frames += kRun) {
    const size_t length = std::min(kRun, count - frames);
    f->db.AddMotion(RealRun(rng, length, 1500), length);
  }
  f->index.Build(f->db.values.data(), f->db.frame_count(), kDim, {4, 128, 1});
  return *f;
}

void BM_IndexKnn(benchmark::State& state) {
  if (!NeedReal(state)) return;
  const size_t count = static_cast<size_t>(state.range(0));
  const bool brute = state.range(1) != 0;
  const Fixture& f = FixtureOf(count);
  std::mt19937 rng(5);
  std::vector<uint16_t> queries;
  for (int k = 0; k < 8; ++k) {
    const std::vector<uint16_t> run = RealRun(rng, 8, 1500);
    queries.insert(queries.end(), run.begin(), run.end());
  }
  const size_t query_count = queries.size() / kDim;
  uint32_t idx[8], truth[8];
  uint64_t dist[8];
  size_t q = 0;
  for (auto _ : state) {
    const uint16_t* query = queries.data() + q * kDim;
    q = (q + 1) % query_count;
    if (brute)
      benchmark::DoNotOptimize(BruteForceKnn(f.db.values.data(), count, kDim, query, 8, idx, dist));
    else
      benchmark::DoNotOptimize(f.index.Knn(query, 8, idx, dist));
  }
  if (!brute) {
    size_t hits = 0, total = 0;
    for (size_t k = 0; k < query_count; ++k) {
      const uint16_t* query = queries.data() + k * kDim;
      const size_t got = f.index.Knn(query, 8, idx, dist);
      BruteForceKnn(f.db.values.data(), count, kDim, query, 8, truth, dist);
      const std::set<uint32_t> t(truth, truth + 8);
      for (size_t r = 0; r < got; ++r) hits += t.count(idx[r]);
      total += 8;
    }
    state.counters["recall"] = static_cast<double>(hits) / static_cast<double>(total);
  }
  state.SetLabel(brute ? "brute force" : "FLANN 4 trees, 128 checks");
}
BENCHMARK(BM_IndexKnn)->ArgsProduct({{10000, 100000, 1000000}, {0, 1}})->Unit(benchmark::kMicrosecond);

// One live frame pushed into the streaming matcher (window 8, 64 neighbours per
// frame, 16 shortlisted motions by nearest bound: MatcherParams' defaults); the live
// stream is a real run with the database's noise, looping.
void BM_MatcherPush(benchmark::State& state) {
  if (!NeedReal(state)) return;
  const size_t count = static_cast<size_t>(state.range(0));
  const Fixture& f = FixtureOf(count);
  std::mt19937 rng(6);
  const std::vector<uint16_t> live = RealRun(rng, 120, 1500);
  const size_t live_frames = live.size() / kDim;
  StreamingMatcher matcher(&f.db, &f.index, MatcherParams{});
  size_t i = 0, pushes = 0, matched = 0;
  for (auto _ : state) {
    const MatchResult r = matcher.Push(live.data() + i * kDim);
    matched += r.matched ? 1 : 0;
    i = (i + 1) % live_frames;
    ++pushes;
  }
  state.counters["cells"] = static_cast<double>(matcher.cells()) / static_cast<double>(pushes);
  state.counters["matched"] = static_cast<double>(matched) / static_cast<double>(pushes);
  state.SetLabel("window 8, 16 motions, FLANN shortlist");
}
BENCHMARK(BM_MatcherPush)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
