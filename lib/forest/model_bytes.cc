#include "lib/forest/model_bytes.h"

#include <string>

namespace depthcap::forest {
namespace {

constexpr char kMagic[8] = {'D', 'C', 'F', 'O', 'R', 'E', 'S', 'T'};
constexpr uint32_t kMaxTrees = 64;
constexpr uint32_t kMaxNodes = 1u << 24;
constexpr size_t kNodeBytes = 7 * 4;
constexpr size_t kVoteBytes = 8;

void PutU16(std::vector<uint8_t>* out, uint16_t v) {
  out->push_back(static_cast<uint8_t>(v));
  out->push_back(static_cast<uint8_t>(v >> 8));
}
void PutU32(std::vector<uint8_t>* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void PutU64(std::vector<uint8_t>* out, uint64_t v) {
  for (int i = 0; i < 8; ++i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void PutI32(std::vector<uint8_t>* out, int32_t v) { PutU32(out, static_cast<uint32_t>(v)); }

// Reads little-endian integers off a byte range; every read checks the length.
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  size_t offset() const { return at_; }
  size_t left() const { return size_ - at_; }
  bool U8(uint8_t* v) {
    if (left() < 1) return false;
    *v = data_[at_++];
    return true;
  }
  bool U16(uint16_t* v) {
    if (left() < 2) return false;
    *v = static_cast<uint16_t>(data_[at_] | data_[at_ + 1] << 8);
    at_ += 2;
    return true;
  }
  bool U32(uint32_t* v) {
    if (left() < 4) return false;
    *v = 0;
    for (int i = 0; i < 4; ++i) *v |= static_cast<uint32_t>(data_[at_ + static_cast<size_t>(i)]) << (8 * i);
    at_ += 4;
    return true;
  }
  bool U64(uint64_t* v) {
    if (left() < 8) return false;
    *v = 0;
    for (int i = 0; i < 8; ++i) *v |= static_cast<uint64_t>(data_[at_ + static_cast<size_t>(i)]) << (8 * i);
    at_ += 8;
    return true;
  }
  bool I32(int32_t* v) {
    uint32_t u;
    if (!U32(&u)) return false;
    *v = static_cast<int32_t>(u);
    return true;
  }
  bool I16(int16_t* v) {
    uint16_t u;
    if (!U16(&u)) return false;
    *v = static_cast<int16_t>(u);
    return true;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t at_ = 0;
};

Status Bad(const std::string& what) { return Status::Corruption("forest model: " + what); }

Status ParseTree(Reader* r, size_t k, Tree* tree) {
  const std::string name = "tree " + std::to_string(k);
  uint32_t nodes = 0, leaves = 0, votes = 0;
  if (!r->U32(&nodes) || !r->U32(&leaves) || !r->U32(&votes)) return Bad(name + ": truncated header");
  if (nodes > kMaxNodes) return Bad(name + ": " + std::to_string(nodes) + " nodes (at most 2^24)");
  if (leaves != nodes + 1)
    return Bad(name + ": " + std::to_string(leaves) + " leaves for " + std::to_string(nodes) + " nodes");
  if (votes > static_cast<uint64_t>(leaves) * kMaxLeafVotes)
    return Bad(name + ": " + std::to_string(votes) + " votes for " + std::to_string(leaves) + " leaves");
  const uint64_t need = uint64_t{nodes} * kNodeBytes + leaves + uint64_t{votes} * kVoteBytes;
  if (r->left() < need)
    return Bad(name + ": truncated: needs " + std::to_string(need) + " bytes, " + std::to_string(r->left()) + " left");
  tree->nodes.resize(nodes);
  for (uint32_t i = 0; i < nodes; ++i) {
    SplitNode& n = tree->nodes[i];
    r->I32(&n.feature.ux), r->I32(&n.feature.uy), r->I32(&n.feature.vx), r->I32(&n.feature.vy);
    r->I32(&n.threshold), r->I32(&n.children[0]), r->I32(&n.children[1]);
    for (int32_t c : n.children) {
      const bool ok =
          c >= 0 ? c > static_cast<int32_t>(i) && static_cast<uint32_t>(c) < nodes : static_cast<uint32_t>(~c) < leaves;
      if (!ok) return Bad(name + ": node " + std::to_string(i) + " has child " + std::to_string(c) + " out of range");
    }
  }
  tree->leaf_begin.assign(1, 0);
  tree->leaf_begin.reserve(size_t{leaves} + 1);
  for (uint32_t l = 0; l < leaves; ++l) {
    uint8_t count = 0;
    r->U8(&count);
    if (count > kMaxLeafVotes)
      return Bad(name + ": leaf " + std::to_string(l) + " has " + std::to_string(count) + " votes (at most 60)");
    tree->leaf_begin.push_back(tree->leaf_begin.back() + count);
  }
  if (tree->leaf_begin.back() != votes)
    return Bad(name + ": the leaves count " + std::to_string(tree->leaf_begin.back()) + " votes, the header " +
               std::to_string(votes));
  tree->votes.resize(votes);
  for (uint32_t l = 0; l < leaves; ++l) {
    for (uint32_t i = tree->leaf_begin[l]; i < tree->leaf_begin[l + 1]; ++i) {
      Vote& v = tree->votes[i];
      r->I16(&v.dx), r->I16(&v.dy), r->I16(&v.dz), r->U8(&v.joint), r->U8(&v.weight);
      // The message only for a bad vote: building it for every vote cost as much as
      // the parse itself.
      auto what = [&] { return name + ": vote " + std::to_string(i); };
      if (v.joint >= kJointCount) return Bad(what() + " has joint " + std::to_string(v.joint) + " (at most 14)");
      if (v.weight == 0) return Bad(what() + " has weight 0");
      if (i > tree->leaf_begin[l] && v.joint < tree->votes[i - 1].joint) return Bad(what() + ": joints out of order");
    }
  }
  return Status::Ok();
}

}  // namespace

uint64_t Fnv1a64(const uint8_t* data, size_t n) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (size_t i = 0; i < n; ++i) h = (h ^ data[i]) * 0x100000001B3ull;
  return h;
}

std::vector<uint8_t> SerializeForest(const Forest& f) {
  std::vector<uint8_t> out(kMagic, kMagic + 8);
  PutU32(&out, kModelVersion);
  PutU32(&out, static_cast<uint32_t>(kJointCount));
  PutU32(&out, static_cast<uint32_t>(f.trees.size()));
  for (const Tree& t : f.trees) {
    PutU32(&out, static_cast<uint32_t>(t.nodes.size()));
    PutU32(&out, t.leaf_count());
    PutU32(&out, static_cast<uint32_t>(t.votes.size()));
    for (const SplitNode& n : t.nodes) {
      for (int32_t v :
           {n.feature.ux, n.feature.uy, n.feature.vx, n.feature.vy, n.threshold, n.children[0], n.children[1]})
        PutI32(&out, v);
    }
    for (uint32_t l = 0; l < t.leaf_count(); ++l)
      out.push_back(static_cast<uint8_t>(t.leaf_begin[l + 1] - t.leaf_begin[l]));
    for (const Vote& v : t.votes) {
      PutU16(&out, static_cast<uint16_t>(v.dx)), PutU16(&out, static_cast<uint16_t>(v.dy));
      PutU16(&out, static_cast<uint16_t>(v.dz)), out.push_back(v.joint), out.push_back(v.weight);
    }
  }
  PutU64(&out, Fnv1a64(out.data(), out.size()));
  return out;
}

Result<Forest> ParseForest(const std::vector<uint8_t>& bytes) {
  if (bytes.size() < 8 || !std::equal(kMagic, kMagic + 8, bytes.begin()))
    return Bad("not a forest model (the magic \"DCFOREST\" is missing)");
  if (bytes.size() < 8 + 12 + 8)
    return Bad("truncated: " + std::to_string(bytes.size()) + " bytes, no room for a header");
  Reader r(bytes.data() + 8, bytes.size() - 8 - 8);
  uint32_t version = 0, joints = 0, trees = 0;
  r.U32(&version), r.U32(&joints), r.U32(&trees);
  if (version == 1) {
    return Status::NotSupported(
        "forest model: version 1, whose features read a fixed depth off the person (this build reads version 2: "
        "train the model again with depthcap train-pose)");
  }
  if (version != kModelVersion) {
    return Status::NotSupported("forest model: version " + std::to_string(version) + " (this build reads version " +
                                std::to_string(kModelVersion) + ")");
  }
  if (joints != kJointCount)
    return Status::NotSupported("forest model: " + std::to_string(joints) + " joints (this build has 15)");
  if (trees < 1 || trees > kMaxTrees) return Bad(std::to_string(trees) + " trees (1..64)");
  Forest f;
  f.trees.resize(trees);
  for (size_t k = 0; k < trees; ++k) DEPTHCAP_RETURN_IF_ERROR(ParseTree(&r, k, &f.trees[k]));
  if (r.left() != 0) return Bad(std::to_string(r.left()) + " bytes after the last tree");
  uint64_t check = 0;
  Reader tail(bytes.data() + bytes.size() - 8, 8);
  tail.U64(&check);
  if (check != Fnv1a64(bytes.data(), bytes.size() - 8)) return Bad("check value mismatch (the bytes were altered)");
  return f;
}

}  // namespace depthcap::forest
