#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include "lib/match/dtw.h"
#include "lib/match/shortlist.h"

using namespace depthcap;

namespace {

// One-value frames: motion 0 = {0, 10, 20}, motion 1 = {1000}, motion 2 = {5000, 5001, 5002, 5003}.
FeatureDatabase Tiny() {
  FeatureDatabase db;
  db.dim = 1;
  db.AddMotion({0, 10, 20}, 3);
  db.AddMotion({1000}, 1);
  db.AddMotion({5000, 5001, 5002, 5003}, 4);
  return db;
}

FrameHits Hits(uint64_t bound, std::vector<FrameHits::Hit> hits) {
  FrameHits f;
  f.bound = bound;
  f.hits = std::move(hits);
  return f;
}

}  // namespace

TEST_CASE("a frame's hits are grouped by motion with votes, nearest distance and the k-th distance",
          "[match][shortlist]") {
  const FeatureDatabase db = Tiny();
  FrameIndex index;
  index.Build(db.values.data(), db.frame_count(), db.dim, {4, kExactChecks, 1});
  const uint16_t q = 12;
  const FrameHits h = QueryFrameHits(index, db, &q, 4);
  REQUIRE(h.hits.size() == 2);
  CHECK(h.hits[0].motion == 0);
  CHECK(h.hits[0].votes == 3);
  CHECK(h.hits[0].nearest == 4);  // (12 - 10)^2
  CHECK(h.hits[1].motion == 1);
  CHECK(h.hits[1].votes == 1);
  CHECK(h.bound == 988u * 988u);
  CHECK(h.nearest_frames == std::vector<uint32_t>{1, 2, 0, 3});
  REQUIRE(h.nearest_distances.size() == 4);
  CHECK(h.nearest_distances.front() == 4u);  // frame 1, the nearest hit's distance
  CHECK(h.nearest_distances.back() == h.bound);
  CHECK(std::is_sorted(h.nearest_distances.begin(), h.nearest_distances.end()));
}

TEST_CASE("nearest-bound ranking prefers a close motion over one with many far hits", "[match][shortlist]") {
  // Motion 0 is hit by every neighbour of both frames but far away; motion 1 once, very close.
  const FrameHits a = Hits(1000, {{0, 7, 900}, {1, 1, 10}});
  const FrameHits b = Hits(1000, {{0, 8, 950}});
  std::vector<uint32_t> out;
  RankMotions({&a, &b}, 3, {8, 5, ShortlistRanking::kVotes}, &out);
  CHECK(out == std::vector<uint32_t>{0, 1});
  // Bound: motion 0 = 900 + 950, motion 1 = 10 + 1000 (not hit by b: its k-th distance).
  RankMotions({&a, &b}, 3, {8, 5, ShortlistRanking::kNearestBound}, &out);
  CHECK(out == std::vector<uint32_t>{1, 0});
  RankMotions({&a, &b}, 3, {8, 1, ShortlistRanking::kNearestBound}, &out);
  CHECK(out == std::vector<uint32_t>{1});
}

TEST_CASE("with an exact index the nearest-bound shortlist holds the exhaustive DTW 1-NN", "[match][shortlist]") {
  std::mt19937 rng(5);
  FeatureDatabase db;
  db.dim = 6;
  std::uniform_int_distribution<int> start(0, 65535), step(-3000, 3000), noise(-2000, 2000);
  for (int k = 0; k < 40; ++k) {
    const size_t length = 10 + rng() % 60;  // lengths differ: votes favour long motions
    std::vector<uint16_t> frames(length * db.dim);
    for (size_t d = 0; d < db.dim; ++d) {
      int v = start(rng);
      for (size_t i = 0; i < length; ++i)
        frames[i * db.dim + d] = static_cast<uint16_t>(v = std::clamp(v + step(rng), 0, 65535));
    }
    db.AddMotion(frames, length);
  }
  FrameIndex index;
  index.Build(db.values.data(), db.frame_count(), db.dim, {4, kExactChecks, 1});
  std::vector<SequenceView> all;
  for (size_t k = 0; k < db.motions.size(); ++k) all.push_back(db.motion(k));
  DtwWorkspace ws;
  int recalled = 0, queries = 0;
  for (uint32_t k = 0; k < db.motions.size(); k += 2) {
    const SequenceView m = db.motion(k);
    std::vector<uint16_t> q(m.data, m.data + m.length * m.dim);
    for (uint16_t& v : q) v = static_cast<uint16_t>(std::clamp(v + noise(rng), 0, 65535));
    const SequenceView query{q.data(), m.length, m.dim};
    uint64_t d = 0;
    const size_t best = NearestByDtw(query, all, kNoBand, &d, &ws);
    std::vector<uint32_t> list;
    Shortlist(index, db, query, {16, 3, ShortlistRanking::kNearestBound}, &list);
    REQUIRE(list.size() <= 3);
    recalled += std::find(list.begin(), list.end(), best) != list.end();
    ++queries;
    // The bound-ordered search finds the same motion at the same distance, visiting fewer.
    uint64_t got_d = 0;
    size_t visited = 0;
    CHECK(NearestByBound(index, db, query, 16, &got_d, &ws, &visited) == best);
    CHECK(got_d == d);
    CHECK(visited < db.motions.size());
    std::vector<uint64_t> exact;
    for (const SequenceView& c : all) exact.push_back(FullDtw(query, c));
    std::sort(exact.begin(), exact.end());
    std::vector<MotionDistance> three;
    KNearestByBound(index, db, query, 16, 3, &three, &ws);
    REQUIRE(three.size() == 3);
    for (size_t r = 0; r < 3; ++r) CHECK(three[r].distance == exact[r]);
    CHECK(three[0].motion == best);
    // The exact row/column bounds need no index and visit fewer motions still.
    const std::vector<uint64_t> bounds = RowColumnBounds(query, db);
    for (size_t c = 0; c < all.size(); ++c) REQUIRE(bounds[c] <= FullDtw(query, all[c]));
    KNearestByExactBound(db, query, 3, &three, &ws, &visited);
    REQUIRE(three.size() == 3);
    for (size_t r = 0; r < 3; ++r) CHECK(three[r].distance == exact[r]);
    CHECK(visited < db.motions.size());
  }
  CHECK(recalled == queries);
}

TEST_CASE("nearest bounds: a motion's sum of nearest hits, else the frames' bounds", "[match][shortlist]") {
  const FrameHits a = Hits(1000, {{0, 7, 900}, {1, 1, 10}});
  const FrameHits b = Hits(500, {{0, 8, 450}});
  CHECK(NearestBounds({&a, &b}, 3) == std::vector<uint64_t>{900 + 450, 10 + 500, 1000 + 500});
}
