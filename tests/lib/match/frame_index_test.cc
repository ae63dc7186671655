#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "lib/match/frame_index.h"

using namespace depthcap;

namespace {

std::vector<uint16_t> RandomPoints(std::mt19937& rng, size_t count, size_t dim, int max_value) {
  std::uniform_int_distribution<int> v(0, max_value);
  std::vector<uint16_t> p(count * dim);
  for (uint16_t& x : p) x = static_cast<uint16_t>(v(rng));
  return p;
}

// Every approximate answer: sorted, distinct, exact distances, never better than the
// truth rank by rank; `exact` ones equal the brute force up to ties.
void CheckAgainstBruteForce(const std::vector<uint16_t>& pts, size_t dim, const FrameIndex& index,
                            const uint16_t* query, size_t k, bool exact, size_t* hits) {
  const size_t count = pts.size() / dim;
  std::vector<uint32_t> gi(k), bi(k);
  std::vector<uint64_t> gd(k), bd(k);
  const size_t got = index.Knn(query, k, gi.data(), gd.data());
  const size_t want = BruteForceKnn(pts.data(), count, dim, query, k, bi.data(), bd.data());
  REQUIRE(want == std::min(k, count));
  REQUIRE(got <= want);
  std::set<uint32_t> seen;
  for (size_t r = 0; r < got; ++r) {
    REQUIRE(gi[r] < count);
    REQUIRE(seen.insert(gi[r]).second);
    uint64_t d = 0;
    for (size_t c = 0; c < dim; ++c) {
      const int64_t diff = static_cast<int64_t>(pts[gi[r] * dim + c]) - query[c];
      d += static_cast<uint64_t>(diff * diff);
    }
    REQUIRE(gd[r] == d);
    if (r > 0) REQUIRE(gd[r - 1] <= gd[r]);
    REQUIRE(gd[r] >= bd[r]);
  }
  const std::set<uint32_t> truth(bi.begin(), bi.begin() + static_cast<long>(want));
  for (size_t r = 0; r < got; ++r) *hits += truth.count(gi[r]);
  if (exact) {
    REQUIRE(got == want);
    REQUIRE(gd == bd);
    for (size_t r = 0; r < k; ++r) {
      if ((r == 0 || bd[r - 1] != bd[r]) && (r + 1 == k || bd[r + 1] != bd[r])) REQUIRE(gi[r] == bi[r]);
    }
  }
}

}  // namespace

TEST_CASE("every query against the brute-force kNN, exact and approximate", "[match][index]") {
  std::mt19937 rng(3);
  for (size_t dim : {1u, 2u, 4u, 16u}) {
    for (int max_value : {3, 65535}) {
      const size_t count = 500;
      const std::vector<uint16_t> pts = RandomPoints(rng, count, dim, max_value);
      FrameIndex exact, approx;
      exact.Build(pts.data(), count, dim, {4, kExactChecks, 1});
      approx.Build(pts.data(), count, dim, {4, 64, 1});
      REQUIRE(exact.size() == count);
      REQUIRE(approx.size() == count);
      const std::vector<uint16_t> queries = RandomPoints(rng, 100, dim, max_value);
      size_t hits = 0;
      for (size_t q = 0; q < 100; ++q) {
        CheckAgainstBruteForce(pts, dim, exact, queries.data() + q * dim, 10, true, &hits);
        CheckAgainstBruteForce(pts, dim, approx, queries.data() + q * dim, 10, false, &hits);
      }
    }
  }
}

TEST_CASE("approximate search keeps most true neighbours", "[match][index]") {
  std::mt19937 rng(9);
  const size_t count = 5000, dim = 16;
  const std::vector<uint16_t> pts = RandomPoints(rng, count, dim, 65535);
  FrameIndex index;
  index.Build(pts.data(), count, dim, {4, 256, 1});
  size_t hits = 0, total = 0;
  for (int q = 0; q < 200; ++q) {
    // Queries near database points, as live frames are near recorded ones.
    std::vector<uint16_t> query(pts.begin() + q * 7 * static_cast<long>(dim),
                                pts.begin() + (q * 7 + 1) * static_cast<long>(dim));
    for (uint16_t& v : query)
      v = static_cast<uint16_t>(std::clamp<int>(v + static_cast<int>(rng() % 2001) - 1000, 0, 65535));
    uint32_t gi[5], bi[5];
    uint64_t gd[5], bd[5];
    const size_t got = index.Knn(query.data(), 5, gi, gd);
    BruteForceKnn(pts.data(), count, dim, query.data(), 5, bi, bd);
    std::set<uint32_t> truth(bi, bi + 5);
    for (size_t r = 0; r < got; ++r) hits += truth.count(gi[r]);
    total += 5;
    REQUIRE(gi[0] == bi[0]);  // the near point itself is always found
  }
  CHECK(static_cast<double>(hits) / static_cast<double>(total) > 0.5);
}

TEST_CASE("empty, tiny and duplicate indexes", "[match][index]") {
  FrameIndex index;
  const uint16_t q[2] = {1, 2};
  uint32_t idx[8];
  uint64_t dist[8];
  CHECK(index.Knn(q, 3, idx, dist) == 0);  // never built
  index.Build(nullptr, 0, 2);
  CHECK(index.size() == 0);
  CHECK(index.Knn(q, 3, idx, dist) == 0);
  const std::vector<uint16_t> same(6 * 2, 7);
  index.Build(same.data(), 6, 2, {4, kExactChecks, 1});
  REQUIRE(index.Knn(q, 8, idx, dist) == 6);  // k > size: all of them
  std::set<uint32_t> seen(idx, idx + 6);
  CHECK(seen.size() == 6);
  for (int r = 0; r < 6; ++r) CHECK(dist[r] == 36 + 25);
  index.Build(same.data(), 6, 2, {4, 64, 1});  // the trees, on all-equal points
  REQUIRE(index.Knn(q, 8, idx, dist) == 6);
  CHECK(std::set<uint32_t>(idx, idx + 6).size() == 6);
  for (int r = 0; r < 6; ++r) CHECK(dist[r] == 36 + 25);
  const uint16_t one[2] = {100, 200};
  index.Build(one, 1, 2);
  REQUIRE(index.Knn(q, 1, idx, dist) == 1);
  CHECK(idx[0] == 0);
  CHECK(dist[0] == 99u * 99u + 198u * 198u);
}

namespace {

// FNV-1a 64 over every answer (indices and distances) of `queries` queries of an
// index over `count` pseudo-random points (an LCG, so every platform makes the same
// points; every 7th point a copy of the one before, as in databases of repeated
// motions), built and searched on a thread of its own: FLANN shuffles with OpenCV's
// per-thread generator, which starts from the same state on every new thread.
uint64_t AnswersDigest(size_t count, size_t dim, size_t queries, size_t k) {
  uint64_t digest = 0xcbf29ce484222325ull;
  std::thread([&] {
    uint32_t state = 2463534242u;
    auto next = [&state] {
      state = state * 1664525u + 1013904223u;
      return static_cast<uint16_t>((state >> 16) % 4001);
    };
    std::vector<uint16_t> pts(count * dim);
    for (size_t i = 0; i < count; ++i) {
      for (size_t c = 0; c < dim; ++c) pts[i * dim + c] = i % 7 == 6 ? pts[(i - 1) * dim + c] : next();
    }
    FrameIndex index;
    index.Build(pts.data(), count, dim);
    std::vector<uint16_t> query(dim);
    std::vector<uint32_t> ids(k);
    std::vector<uint64_t> dist(k);
    auto mix = [&digest](uint64_t v) {
      for (int b = 0; b < 8; ++b) digest = (digest ^ ((v >> (8 * b)) & 0xff)) * 0x100000001b3ull;
    };
    for (size_t q = 0; q < queries; ++q) {
      for (uint16_t& v : query) v = next();
      const size_t got = index.Knn(query.data(), k, ids.data(), dist.data());
      mix(got);
      for (size_t r = 0; r < got; ++r) mix(ids[r]), mix(dist[r]);
    }
  }).join();
  return digest;
}

}  // namespace

// The trees are FLANN's own, whatever frame_index.cc is compiled with (-O3 vectorises
// FLANN's node split, which must compute the same floats): the digests were recorded
// on x86-64 with OpenCV's KDTreeIndex (4.6) compiled at -O2.
// A change of the trees changes which approximate neighbours a query finds, so the
// daemon's output. Elsewhere (arm64 under qemu in CI) the recorded values are not
// asserted, only that a build on a fresh thread gives the same answers every time.
TEST_CASE("the approximate answers are those of FLANN's own trees", "[match][index]") {
  const uint64_t large = AnswersDigest(6000, 77, 300, 8), small = AnswersDigest(500, 16, 100, 4);
  CHECK(AnswersDigest(500, 16, 100, 4) == small);
#if defined(__x86_64__)
  CHECK(large == 0x518b4a7b7d7de3a7ull);
  CHECK(small == 0xa05fde12fc530e81ull);
#else
  CHECK(large != small);
#endif
}
