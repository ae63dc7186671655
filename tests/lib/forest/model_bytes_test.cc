#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "lib/forest/model_bytes.h"
#include "lib/forest/rng.h"
#include "lib/forest/train.h"
#include "tests/lib/forest/synthetic_frames.h"

namespace depthcap::forest {
namespace {

// A small trained forest (2 trees, depth 3).
const Forest& SmallForest() {
  static const Forest forest = [] {
    const std::vector<testing::SyntheticFrame> frames = testing::RenderFrames(2, 0, 5);
    TrainingSet set;
    for (size_t i = 0; i < frames.size(); ++i)
      set.AddFrame(frames[i].frame, frames[i].mask, frames[i].truth, 60, SubSeed(1, i));
    TrainOptions o;
    o.trees = 2;
    o.max_depth = 3;
    o.features = 10;
    o.min_leaf = 5;
    return *TrainForest(set, o);
  }();
  return forest;
}

void PutU32(std::vector<uint8_t>* b, size_t at, uint32_t v) {
  for (size_t i = 0; i < 4; ++i) (*b)[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

// Recomputes the trailing check, so that a deliberate change is judged on its content.
void Reseal(std::vector<uint8_t>* b) {
  const uint64_t h = Fnv1a64(b->data(), b->size() - 8);
  for (size_t i = 0; i < 8; ++i) (*b)[b->size() - 8 + i] = static_cast<uint8_t>(h >> (8 * i));
}

std::string ErrorOf(const std::vector<uint8_t>& b) { return ParseForest(b).status().ToString(); }

TEST_CASE("a forest survives its byte format unchanged", "[forest][model]") {
  const Forest& f = SmallForest();
  REQUIRE(f.trees.size() == 2);
  REQUIRE(f.trees[0].nodes.size() > 3);
  const std::vector<uint8_t> bytes = SerializeForest(f);
  CHECK(std::string(bytes.begin(), bytes.begin() + 8) == "DCFOREST");
  CHECK(bytes[8] == 2);  // version, little-endian
  const Result<Forest> back = ParseForest(bytes);
  REQUIRE(back.ok());
  REQUIRE(back->trees.size() == f.trees.size());
  for (size_t k = 0; k < f.trees.size(); ++k) {
    CHECK(back->trees[k].leaf_begin == f.trees[k].leaf_begin);
    CHECK(back->trees[k].votes == f.trees[k].votes);
    REQUIRE(back->trees[k].nodes.size() == f.trees[k].nodes.size());
    for (size_t i = 0; i < f.trees[k].nodes.size(); ++i) {
      CHECK(back->trees[k].nodes[i].feature == f.trees[k].nodes[i].feature);
      CHECK(back->trees[k].nodes[i].threshold == f.trees[k].nodes[i].threshold);
    }
  }
  CHECK(SerializeForest(*back) == bytes);
}

TEST_CASE("the loader refuses every truncation and every altered byte", "[forest][model]") {
  const std::vector<uint8_t> bytes = SerializeForest(SmallForest());
  for (size_t n = 0; n < bytes.size(); ++n) {
    const Result<Forest> r = ParseForest(std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<long>(n)));
    INFO(n << " of " << bytes.size() << " bytes");
    REQUIRE_FALSE(r.ok());
    CHECK(r.status().code() == StatusCode::kCorruption);
  }
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::vector<uint8_t> b = bytes;
    b[at] ^= static_cast<uint8_t>(1u << (at % 8));
    INFO("byte " << at << " altered");
    REQUIRE_FALSE(ParseForest(b).ok());
  }
  std::vector<uint8_t> longer = bytes;
  longer.insert(longer.end() - 8, 4, 0);
  Reseal(&longer);
  CHECK(ErrorOf(longer).find("bytes after the last tree") != std::string::npos);
}

TEST_CASE("the loader names what is wrong", "[forest][model]") {
  const std::vector<uint8_t> bytes = SerializeForest(SmallForest());
  CHECK(ErrorOf({}).find("DCFOREST") != std::string::npos);
  CHECK(ErrorOf(std::vector<uint8_t>(bytes.size(), 0xAB)).find("DCFOREST") != std::string::npos);
  std::vector<uint8_t> b = bytes;
  PutU32(&b, 8, 3);
  Reseal(&b);
  CHECK(ParseForest(b).status().code() == StatusCode::kNotSupported);
  CHECK(ErrorOf(b).find("version 3") != std::string::npos);
  PutU32(&b, 8, 1);  // the fixed off-person depth's: to be trained again
  Reseal(&b);
  CHECK(ParseForest(b).status().code() == StatusCode::kNotSupported);
  CHECK(ErrorOf(b).find("train the model again") != std::string::npos);
  b = bytes;
  PutU32(&b, 12, 20);
  Reseal(&b);
  CHECK(ErrorOf(b).find("20 joints") != std::string::npos);
  b = bytes;
  PutU32(&b, 16, 0);
  Reseal(&b);
  CHECK(ErrorOf(b).find("0 trees") != std::string::npos);
  // Tree 0's header sits at 20: nodes, leaves, votes; then its nodes (7 x i32 each),
  // one count byte per leaf, the votes (8 bytes each).
  const Tree& t0 = SmallForest().trees[0];
  const size_t counts = 32 + t0.nodes.size() * 28, first_vote = counts + t0.leaf_count();
  b = bytes;
  PutU32(&b, 24, 3);
  Reseal(&b);
  CHECK(ErrorOf(b).find("tree 0: 3 leaves") != std::string::npos);
  b = bytes;
  PutU32(&b, 32 + 5 * 4, 0);  // node 0's left child: itself (a loop)
  Reseal(&b);
  CHECK(ErrorOf(b).find("tree 0: node 0 has child 0 out of range") != std::string::npos);
  b = bytes;
  b[counts] = static_cast<uint8_t>(b[counts] + 1);  // leaf 0 claims a vote more
  Reseal(&b);
  CHECK(ErrorOf(b).find("the leaves count") != std::string::npos);
  REQUIRE(t0.votes.size() > 0);
  b = bytes;
  b[first_vote + 6] = 15;  // joint 15
  Reseal(&b);
  CHECK(ErrorOf(b).find("has joint 15") != std::string::npos);
  b = bytes;
  b[first_vote + 7] = 0;  // weight 0
  Reseal(&b);
  CHECK(ErrorOf(b).find("weight 0") != std::string::npos);
  b = bytes;
  b[b.size() - 1] ^= 0x80;
  CHECK(ErrorOf(b).find("check value") != std::string::npos);
  b = bytes;
  b.resize(40);
  CHECK(ErrorOf(b).find("truncated") != std::string::npos);
}

}  // namespace
}  // namespace depthcap::forest
