#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "lib/match/dtw.h"

using namespace depthcap;

namespace {

struct Seq {
  std::vector<uint16_t> values;
  size_t length = 0;
  size_t dim = 0;
  SequenceView view() const { return {values.data(), length, dim}; }
};

// Random values, either over the full range or a narrow one (many ties).
Seq RandomSeq(std::mt19937& rng, size_t length, size_t dim, uint16_t max_value) {
  std::uniform_int_distribution<int> value(0, max_value);
  Seq s{std::vector<uint16_t>(length * dim), length, dim};
  for (uint16_t& v : s.values) v = static_cast<uint16_t>(value(rng));
  return s;
}

// A smooth random walk: closer to real descriptor sequences than white noise.
Seq RandomWalk(std::mt19937& rng, size_t length, size_t dim) {
  std::uniform_int_distribution<int> start(0, 65535), step(-3000, 3000);
  Seq s{std::vector<uint16_t>(length * dim), length, dim};
  for (size_t d = 0; d < dim; ++d) {
    int v = start(rng);
    for (size_t i = 0; i < length; ++i) {
      v = std::clamp(v + step(rng), 0, 65535);
      s.values[i * dim + d] = static_cast<uint16_t>(v);
    }
  }
  return s;
}

// Minimum over every warping path by plain recursion (tiny sizes only).
uint64_t PathMinimum(const SequenceView& a, const SequenceView& b, size_t i, size_t j) {
  const uint64_t c = FrameCost(a.frame(i), b.frame(j), a.dim);
  if (i == 0 && j == 0) return c;
  uint64_t best = kDtwInfinity;
  if (i > 0) best = std::min(best, PathMinimum(a, b, i - 1, j));
  if (j > 0) best = std::min(best, PathMinimum(a, b, i, j - 1));
  if (i > 0 && j > 0) best = std::min(best, PathMinimum(a, b, i - 1, j - 1));
  return c + best;
}

struct RandomPair {
  Seq a, b;
  int band;
};

RandomPair MakePair(std::mt19937& rng) {
  std::uniform_int_distribution<int> len(1, 60), dim(1, 6), band(-1, 12), kind(0, 2);
  const size_t d = static_cast<size_t>(dim(rng));
  const size_t n = static_cast<size_t>(len(rng)), m = static_cast<size_t>(len(rng));
  const int k = kind(rng);
  RandomPair p;
  if (k == 0) {
    p.a = RandomSeq(rng, n, d, 65535);
    p.b = RandomSeq(rng, m, d, 65535);
  } else if (k == 1) {
    p.a = RandomSeq(rng, n, d, 3);
    p.b = RandomSeq(rng, m, d, 3);
  } else {
    p.a = RandomWalk(rng, n, d);
    p.b = RandomWalk(rng, m, d);
  }
  p.band = band(rng);
  return p;
}

}  // namespace

TEST_CASE("the oracle is the minimum over every warping path", "[match][dtw]") {
  std::mt19937 rng(7);
  for (int t = 0; t < 300; ++t) {
    const size_t n = 1 + rng() % 5, m = 1 + rng() % 5, d = 1 + rng() % 3;
    const Seq a = RandomSeq(rng, n, d, 1000), b = RandomSeq(rng, m, d, 1000);
    REQUIRE(FullDtw(a.view(), b.view()) == PathMinimum(a.view(), b.view(), n - 1, m - 1));
  }
}

TEST_CASE("band ranges are non-empty, monotone, connected and hold both corners", "[match][dtw]") {
  for (size_t n = 1; n <= 40; ++n) {
    for (size_t m = 1; m <= 40; ++m) {
      for (int band = -1; band <= 5; ++band) {
        ColumnRange prev{0, 0};
        for (size_t i = 0; i < n; ++i) {
          const ColumnRange r = BandRange(i, n, m, band);
          REQUIRE(r.lo <= r.hi);
          REQUIRE(r.hi < m);
          if (i == 0) REQUIRE(r.lo == 0);
          if (i == n - 1) REQUIRE(r.hi == m - 1);
          if (i > 0) {
            REQUIRE(r.lo >= prev.lo);
            REQUIRE(r.hi >= prev.hi);
            REQUIRE(r.lo <= prev.hi + 1);
          }
          prev = r;
        }
      }
    }
  }
}

TEST_CASE("pruned DTW equals the oracle bit for bit on 10^4 random pairs", "[match][dtw]") {
  std::mt19937 rng(2024);
  DtwWorkspace ws;
  DtwStats stats;
  int abandoned = 0, exact = 0;
  for (int t = 0; t < 10000; ++t) {
    const RandomPair p = MakePair(rng);
    const uint64_t oracle = FullDtw(p.a.view(), p.b.view(), p.band);
    REQUIRE(PrunedDtw(p.a.view(), p.b.view(), p.band, kDtwInfinity, &ws) == oracle);
    // Lower bounds never exceed the distance.
    REQUIRE(LbKim(p.a.view(), p.b.view(), p.band) <= oracle);
    REQUIRE(LbKeogh(p.a.view(), p.b.view(), p.band, &ws) <= oracle);
    REQUIRE(LbKeoghReverse(p.a.view(), p.b.view(), p.band, &ws) <= oracle);
    // Against a best-so-far: exact below it, "no better" at or above it.
    const uint64_t bsf = oracle == 0 ? 1 : (t % 3 == 0 ? oracle : oracle / 2 + rng() % oracle + 1);
    const uint64_t pruned = PrunedDtw(p.a.view(), p.b.view(), p.band, bsf, &ws, &stats);
    if (oracle < bsf) {
      REQUIRE(pruned == oracle);
      ++exact;
    } else {
      REQUIRE(pruned == kDtwInfinity);
      ++abandoned;
    }
  }
  CHECK(exact > 1000);
  CHECK(abandoned > 1000);
}

TEST_CASE("pruned DTW over a band computes fewer cells than the band holds", "[match][dtw]") {
  std::mt19937 rng(5);
  DtwWorkspace ws;
  const Seq a = RandomWalk(rng, 60, 8), b = RandomWalk(rng, 60, 8);
  const uint64_t d = FullDtw(a.view(), b.view(), 6);
  DtwStats all, pruned;
  PrunedDtw(a.view(), b.view(), 6, kDtwInfinity, &ws, &all);
  PrunedDtw(a.view(), b.view(), 6, d / 2, &ws, &pruned);
  CHECK(all.cells == 60 * 13 - 2 * (1 + 2 + 3 + 4 + 5 + 6));  // the whole band
  CHECK(pruned.cells < all.cells);
}

TEST_CASE("1-NN by pruned DTW finds the brute-force nearest, lowest index on ties", "[match][dtw]") {
  std::mt19937 rng(11);
  DtwWorkspace ws;
  DtwStats stats;
  for (int t = 0; t < 300; ++t) {
    const size_t dim = 1 + rng() % 5;
    const int band = static_cast<int>(rng() % 8) - 1;
    std::vector<Seq> db;
    const size_t count = rng() % 20;
    for (size_t k = 0; k < count; ++k) db.push_back(RandomWalk(rng, 1 + rng() % 40, dim));
    if (count > 3) db.push_back(db[1]);  // a duplicate: the earlier one must win
    std::vector<SequenceView> views;
    for (const Seq& s : db) views.push_back(s.view());
    const Seq q = t % 4 == 0 && count > 0 ? db[0] : RandomWalk(rng, 1 + rng() % 40, dim);
    uint64_t best = kDtwInfinity;
    size_t best_index = views.size();
    for (size_t k = 0; k < views.size(); ++k) {
      const uint64_t d = FullDtw(q.view(), views[k], band);
      if (d < best) {
        best = d;
        best_index = k;
      }
    }
    uint64_t got = 0;
    REQUIRE(NearestByDtw(q.view(), views, band, &got, &ws, &stats) == best_index);
    REQUIRE(got == best);
  }
  CHECK(stats.pruned_by_kim + stats.pruned_by_keogh + stats.abandoned > 0);
}

TEST_CASE("an empty database has no nearest sequence", "[match][dtw]") {
  const std::vector<uint16_t> q{1, 2, 3};
  DtwWorkspace ws;
  uint64_t d = 0;
  CHECK(NearestByDtw({q.data(), 3, 1}, {}, kNoBand, &d, &ws) == 0);
  CHECK(d == kDtwInfinity);
}

TEST_CASE("degenerate sequences: empty, length 1, equal", "[match][dtw]") {
  const std::vector<uint16_t> a{10, 20, 30, 40};
  const std::vector<uint16_t> one{13};
  DtwWorkspace ws;
  CHECK(FullDtw({a.data(), 0, 1}, {a.data(), 4, 1}) == kDtwInfinity);
  CHECK(PrunedDtw({a.data(), 0, 1}, {a.data(), 4, 1}, kNoBand, kDtwInfinity, &ws) == kDtwInfinity);
  // One frame against four: every cell of the only row is on the path.
  CHECK(FullDtw({one.data(), 1, 1}, {a.data(), 4, 1}) == 9 + 49 + 289 + 729);
  CHECK(PrunedDtw({one.data(), 1, 1}, {a.data(), 4, 1}, 0, kDtwInfinity, &ws) == 9 + 49 + 289 + 729);
  CHECK(FullDtw({one.data(), 1, 1}, {one.data(), 1, 1}) == 0);
  CHECK(FullDtw({a.data(), 4, 1}, {a.data(), 4, 1}, 0) == 0);
  CHECK(PrunedDtw({a.data(), 4, 1}, {a.data(), 4, 1}, 0, 1, &ws) == 0);
  // Two dims, equal: zero, and zero is never "no better" than a best-so-far of 1.
  CHECK(PrunedDtw({a.data(), 2, 2}, {a.data(), 2, 2}, kNoBand, 1, &ws) == 0);
}

TEST_CASE("maximum values stay exact; sums saturate instead of wrapping", "[match][dtw]") {
  const size_t dim = 64;
  const std::vector<uint16_t> zeros(60 * dim, 0), ones(60 * dim, 65535);
  const uint64_t cell = dim * 65535ull * 65535ull;
  DtwWorkspace ws;
  for (size_t n : {1u, 7u, 60u}) {
    for (size_t m : {1u, 31u, 60u}) {
      const SequenceView a{zeros.data(), n, dim}, b{ones.data(), m, dim};
      const uint64_t expected = std::max(n, m) * cell;  // the shortest path's cell count
      REQUIRE(FullDtw(a, b) == expected);
      REQUIRE(FullDtw(a, b, 0) == expected);
      REQUIRE(PrunedDtw(a, b, 3, kDtwInfinity, &ws) == expected);
    }
  }
  CHECK(SaturatingAdd(kDtwInfinity - 1, 2) == kDtwInfinity);
  CHECK(SaturatingAdd(kDtwInfinity, 0) == kDtwInfinity);
  CHECK(SaturatingAdd(1, 2) == 3);
}

TEST_CASE("subsequence DTW is the best span of the reference", "[match][dtw]") {
  std::mt19937 rng(17);
  DtwWorkspace ws;
  for (int t = 0; t < 400; ++t) {
    const size_t dim = 1 + rng() % 3;
    const Seq q = RandomWalk(rng, 1 + rng() % 8, dim), r = RandomWalk(rng, 1 + rng() % 25, dim);
    uint64_t best = kDtwInfinity;
    size_t best_end = 0;
    for (size_t e = 0; e < r.length; ++e) {
      for (size_t s = 0; s <= e; ++s) {
        const uint64_t d = FullDtw(q.view(), {r.values.data() + s * dim, e - s + 1, dim});
        if (d < best) {
          best = d;
          best_end = e;
        }
      }
    }
    size_t end = 99;
    REQUIRE(SubsequenceDtw(q.view(), r.view(), &end, &ws) == best);
    REQUIRE(end == best_end);
    // The same over precomputed frame costs.
    std::vector<std::vector<uint64_t>> costs(q.length, std::vector<uint64_t>(r.length));
    std::vector<const uint64_t*> rows;
    for (size_t i = 0; i < q.length; ++i) {
      for (size_t j = 0; j < r.length; ++j) costs[i][j] = FrameCost(q.view().frame(i), r.view().frame(j), dim);
      rows.push_back(costs[i].data());
    }
    end = 99;
    REQUIRE(SubsequenceDtwOfCosts(q.length, r.length, rows.data(), &end, &ws) == best);
    REQUIRE(end == best_end);
  }
  size_t end = 5;
  CHECK(SubsequenceDtw({nullptr, 0, 1}, {nullptr, 0, 1}, &end, &ws) == kDtwInfinity);
  CHECK(end == 0);
  end = 5;
  CHECK(SubsequenceDtwOfCosts(0, 0, nullptr, &end, &ws) == kDtwInfinity);
  CHECK(end == 0);
}

TEST_CASE("descriptor-sized pairs (dim 16-30, lengths 20-80) equal the oracle bit for bit", "[match][dtw]") {
  std::mt19937 rng(99);
  DtwWorkspace ws;
  for (int t = 0; t < 400; ++t) {
    const size_t dim = 16 + rng() % 15;
    const Seq a = RandomWalk(rng, 20 + rng() % 61, dim), b = RandomWalk(rng, 20 + rng() % 61, dim);
    const int band = static_cast<int>(rng() % 14) - 1;
    const uint64_t oracle = FullDtw(a.view(), b.view(), band);
    REQUIRE(PrunedDtw(a.view(), b.view(), band, kDtwInfinity, &ws) == oracle);
    REQUIRE(PrunedDtw(a.view(), b.view(), band, oracle + 1, &ws) == oracle);
    REQUIRE(PrunedDtw(a.view(), b.view(), band, oracle, &ws) == kDtwInfinity);
  }
}

TEST_CASE("length-1 sequences, equal sequences and empty candidates in 1-NN", "[match][dtw]") {
  std::mt19937 rng(31);
  DtwWorkspace ws;
  const Seq one_a = RandomSeq(rng, 1, 20, 65535), one_b = RandomSeq(rng, 1, 20, 65535);
  const uint64_t cost = FrameCost(one_a.values.data(), one_b.values.data(), 20);
  for (int band : {-1, 0, 3}) {
    CHECK(FullDtw(one_a.view(), one_b.view(), band) == cost);
    CHECK(PrunedDtw(one_a.view(), one_b.view(), band, kDtwInfinity, &ws) == cost);
    CHECK(LbKim(one_a.view(), one_b.view(), band) == cost);
  }
  // Equal sequences: distance 0 under every band; 1-NN finds the copy even after an
  // empty candidate and a length-1 one.
  const Seq walk = RandomWalk(rng, 50, 24);
  for (int band = -1; band <= 6; ++band) {
    CHECK(FullDtw(walk.view(), walk.view(), band) == 0);
    CHECK(PrunedDtw(walk.view(), walk.view(), band, 1, &ws) == 0);
  }
  const Seq other = RandomWalk(rng, 45, 24), single = RandomWalk(rng, 1, 24);
  const std::vector<SequenceView> candidates{{nullptr, 0, 24}, single.view(), other.view(), walk.view(), walk.view()};
  uint64_t d = 99;
  DtwStats stats;
  CHECK(NearestByDtw(walk.view(), candidates, 4, &d, &ws, &stats) == 3);
  CHECK(d == 0);
  CHECK(stats.pairs == 5);
  // A length-1 query against the candidates: the brute-force answer.
  uint64_t best = kDtwInfinity;
  size_t best_index = candidates.size();
  for (size_t k = 0; k < candidates.size(); ++k) {
    const uint64_t full = FullDtw(single.view(), candidates[k], 4);
    if (full < best) best = full, best_index = k;
  }
  CHECK(NearestByDtw(single.view(), candidates, 4, &d, &ws) == best_index);
  CHECK(d == best);
}

TEST_CASE("sums near 2^64 saturate in the pruned search too", "[match][dtw]") {
  // Cells cannot reach 2^64 with real lengths, so the bound does: a best-so-far just
  // below infinity must not wrap when a prefix and the remaining rows' bound add up.
  const size_t dim = 64;
  const std::vector<uint16_t> zeros(40 * dim, 0), ones(40 * dim, 65535);
  const SequenceView a{zeros.data(), 40, dim}, b{ones.data(), 40, dim};
  DtwWorkspace ws;
  const uint64_t exact = FullDtw(a, b, 2);
  CHECK(exact == 40 * dim * 65535ull * 65535ull);
  CHECK(PrunedDtw(a, b, 2, kDtwInfinity - 1, &ws) == exact);
  CHECK(PrunedDtw(a, b, 2, exact, &ws) == kDtwInfinity);
  CHECK(SaturatingAdd(kDtwInfinity / 2 + 1, kDtwInfinity / 2 + 1) == kDtwInfinity);
}

namespace {

// LB_Keogh by its definition: each frame of `x` against the per-dimension [min, max]
// of `y` over the frames that share a band cell with it (rows of x when x is the
// query, columns when it is the reference).
uint64_t NaiveKeogh(const SequenceView& a, const SequenceView& b, int band, bool reverse) {
  const SequenceView& x = reverse ? b : a;
  const SequenceView& y = reverse ? a : b;
  uint64_t total = 0;
  for (size_t k = 0; k < x.length; ++k) {
    for (size_t d = 0; d < x.dim; ++d) {
      int lo = 65536, hi = -1;
      for (size_t l = 0; l < y.length; ++l) {
        const size_t i = reverse ? l : k, j = reverse ? k : l;
        const ColumnRange r = BandRange(i, a.length, b.length, band);
        if (j < r.lo || j > r.hi) continue;
        lo = std::min<int>(lo, y.frame(l)[d]);
        hi = std::max<int>(hi, y.frame(l)[d]);
      }
      const int v = x.frame(k)[d];
      const uint64_t gap = static_cast<uint64_t>(v < lo ? lo - v : v > hi ? v - hi : 0);
      total += gap * gap;
    }
  }
  return total;
}

}  // namespace

TEST_CASE("LB_Keogh both ways equals its definition (narrow and wide bands)", "[match][dtw]") {
  std::mt19937 rng(41);
  DtwWorkspace ws;
  for (int t = 0; t < 600; ++t) {
    const size_t dim = 1 + rng() % 20;
    const Seq a = RandomWalk(rng, 1 + rng() % 50, dim), b = RandomWalk(rng, 1 + rng() % 50, dim);
    const int band = static_cast<int>(rng() % 30) - 1;
    REQUIRE(LbKeogh(a.view(), b.view(), band, &ws) == NaiveKeogh(a.view(), b.view(), band, false));
    REQUIRE(LbKeoghReverse(a.view(), b.view(), band, &ws) == NaiveKeogh(a.view(), b.view(), band, true));
  }
}
