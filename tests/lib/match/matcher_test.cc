#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "lib/match/matcher.h"

using namespace depthcap;

namespace {

FeatureDatabase RandomDatabase(std::mt19937& rng, size_t motions, size_t dim) {
  FeatureDatabase db;
  db.dim = dim;
  std::uniform_int_distribution<int> start(0, 65535), step(-4000, 4000);
  for (size_t k = 0; k < motions; ++k) {
    const size_t length = 20 + rng() % 30;
    std::vector<uint16_t> frames(length * dim);
    for (size_t d = 0; d < dim; ++d) {
      int v = start(rng);
      for (size_t i = 0; i < length; ++i) {
        v = std::clamp(v + step(rng), 0, 65535);
        frames[i * dim + d] = static_cast<uint16_t>(v);
      }
    }
    db.AddMotion(frames, length);
  }
  return db;
}

// A live frame: a database frame with noise added to each value (clamped to uint16).
std::vector<uint16_t> Noisy(const uint16_t* frame, size_t dim, std::uniform_int_distribution<int>& noise,
                            std::mt19937& rng) {
  std::vector<uint16_t> live(frame, frame + dim);
  for (uint16_t& v : live) v = static_cast<uint16_t>(std::clamp(v + noise(rng), 0, 65535));
  return live;
}

// A random database of `motions` motions (8 values a frame) and its frame index.
struct IndexedDatabase {
  FeatureDatabase db;
  FrameIndex index;
};

IndexedDatabase RandomIndexed(std::mt19937& rng, size_t motions) {
  IndexedDatabase d{RandomDatabase(rng, motions, 8), FrameIndex()};
  d.index.Build(d.db.values.data(), d.db.frame_count(), d.db.dim);
  return d;
}

}  // namespace

TEST_CASE("a replayed database motion is found, frame by frame", "[match][matcher]") {
  std::mt19937 rng(21);
  const FeatureDatabase db = RandomDatabase(rng, 30, 8);
  FrameIndex index;
  index.Build(db.values.data(), db.frame_count(), db.dim);
  for (size_t max_motions : {0u, 8u}) {
    MatcherParams params;
    params.window = 6;
    params.shortlist.max_motions = max_motions;
    StreamingMatcher matcher(&db, &index, params);
    const uint32_t k = 17;
    const SequenceView motion = db.motion(k);
    for (size_t i = 0; i < motion.length; ++i) {
      const MatchResult r = matcher.Push(motion.frame(i));
      REQUIRE(r.matched);
      REQUIRE(r.motion == k);
      REQUIRE(r.frame == i);
      REQUIRE(r.cost == 0);
      REQUIRE(r.confidence == Approx(1.0f));
    }
    CHECK(matcher.cells() > 0);
  }
}

TEST_CASE("the shortlist matcher agrees with the exhaustive one on noisy replays", "[match][matcher]") {
  std::mt19937 rng(22);
  const FeatureDatabase db = RandomDatabase(rng, 40, 8);
  FrameIndex index;
  index.Build(db.values.data(), db.frame_count(), db.dim);
  MatcherParams fast, full;
  fast.shortlist.max_motions = 8;
  full.shortlist.max_motions = 0;
  StreamingMatcher a(&db, &index, fast), b(&db, nullptr, full);
  std::uniform_int_distribution<int> noise(-300, 300);
  size_t agree = 0, total = 0;
  for (uint32_t k = 0; k < 40; k += 3) {
    a.Reset();
    b.Reset();
    const SequenceView motion = db.motion(k);
    for (size_t i = 0; i < motion.length; ++i) {
      const std::vector<uint16_t> live = Noisy(motion.frame(i), db.dim, noise, rng);
      const MatchResult ra = a.Push(live.data()), rb = b.Push(live.data());
      REQUIRE(rb.matched);
      if (ra.motion == rb.motion && ra.frame == rb.frame) {
        REQUIRE(ra.cost == rb.cost);
        ++agree;
      }
      REQUIRE(ra.cost >= rb.cost);  // the exhaustive search is never worse
      ++total;
    }
  }
  CHECK(static_cast<double>(agree) / static_cast<double>(total) > 0.95);
}

TEST_CASE("the frame costs kept from push to push give what each window matched afresh gives", "[match][matcher]") {
  std::mt19937 rng(24);
  const IndexedDatabase data = RandomIndexed(rng, 30);
  const FeatureDatabase& db = data.db;
  const MatcherParams params{.window = 6, .shortlist = {.max_motions = 8}};
  StreamingMatcher matcher(&db, &data.index, params);
  std::uniform_int_distribution<int> noise(-2000, 2000);
  std::vector<std::vector<uint16_t>> window;  // the live frames since the last Reset
  std::set<std::vector<uint32_t>> shortlists;
  DtwWorkspace ws;
  size_t checked = 0;
  for (uint32_t k : {3u, 11u, 20u, 7u}) {  // one live stream through four motions
    if (k == 20) {                         // the person left and came back
      matcher.Reset();
      window.clear();
    }
    const SequenceView motion = db.motion(k);
    for (size_t i = 0; i < motion.length; ++i) {
      const std::vector<uint16_t> live = Noisy(motion.frame(i), db.dim, noise, rng);
      const MatchResult r = matcher.Push(live.data());
      window.push_back(live);
      if (window.size() > params.window) window.erase(window.begin());
      std::vector<uint16_t> flat;
      for (const std::vector<uint16_t>& f : window) flat.insert(flat.end(), f.begin(), f.end());
      const SequenceView query{flat.data(), window.size(), db.dim};
      std::vector<uint32_t> motions;
      for (const MatchResult& m : matcher.ranked()) {
        size_t end = 0;
        REQUIRE(m.cost == SubsequenceDtw(query, db.motion(m.motion), &end, &ws));
        REQUIRE(m.frame == end);
        motions.push_back(m.motion);
        ++checked;
      }
      REQUIRE_FALSE(motions.empty());
      CHECK(r.cost == matcher.ranked()[0].cost);
      std::sort(motions.begin(), motions.end());
      shortlists.insert(motions);
    }
  }
  CHECK(checked > 500);
  CHECK(shortlists.size() > 4);  // the shortlist changed along the stream
}

TEST_CASE("no match: an empty database, and frames far from every motion", "[match][matcher]") {
  FeatureDatabase empty;
  empty.dim = 2;
  FrameIndex index;
  StreamingMatcher m(&empty, &index, {});
  const uint16_t f[2] = {1, 2};
  CHECK_FALSE(m.Push(f).matched);
  std::mt19937 rng(23);
  const FeatureDatabase db = RandomDatabase(rng, 5, 2);
  index.Build(db.values.data(), db.frame_count(), db.dim);
  MatcherParams params;
  params.max_cost_per_frame = 1000;
  StreamingMatcher strict(&db, &index, params);
  CHECK(strict.Push(db.frame(3)).matched);  // exact frame: cost 0
  strict.Reset();
  const uint16_t far[2] = {static_cast<uint16_t>(db.frame(0)[0] ^ 0x8000),
                           static_cast<uint16_t>(db.frame(0)[1] ^ 0x8000)};
  uint64_t nearest = kDtwInfinity;
  for (size_t i = 0; i < db.frame_count(); ++i) nearest = std::min(nearest, FrameCost(far, db.frame(i), 2));
  REQUIRE(nearest > 1000);  // the flipped top bits put it far from every frame
  const MatchResult r = strict.Push(far);
  CHECK_FALSE(r.matched);
  CHECK(r.cost == nearest);
}

TEST_CASE("the matcher ranks every candidate by cost and keeps the newest frame's neighbours", "[match][matcher]") {
  std::mt19937 rng(23);
  const IndexedDatabase data = RandomIndexed(rng, 12);
  const FeatureDatabase& db = data.db;
  const MatcherParams params{.window = 5, .shortlist = {8, 6, ShortlistRanking::kNearestBound}};
  StreamingMatcher matcher(&db, &data.index, params);
  const SequenceView motion = db.motion(4);
  for (size_t i = 0; i < motion.length; ++i) {
    const MatchResult r = matcher.Push(motion.frame(i));
    const std::vector<MatchResult>& ranked = matcher.ranked();
    REQUIRE(!ranked.empty());
    REQUIRE(ranked.size() <= 6);
    CHECK(ranked[0].motion == r.motion);
    CHECK(ranked[0].cost == r.cost);
    for (size_t k = 1; k < ranked.size(); ++k) CHECK(ranked[k - 1].cost <= ranked[k].cost);
    const FrameHits& hits = matcher.newest_hits();
    REQUIRE(hits.nearest_frames.size() == 8);
    CHECK(hits.nearest_frames[0] == db.motions[4].first + i);  // the frame itself, at distance 0
  }
}
