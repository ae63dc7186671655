// The offset-voting regression forest (Girshick et al. 2011): binary trees whose
// split nodes test one depth-comparison feature against an integer threshold and whose
// leaves hold a few votes each: a joint, an offset in mm from the pixel's 3D point to
// it, and a weight (the share of the leaf's training pixels that lay near the joint
// around that offset, 1..255 for 0..1). Joints without a vote in a leaf take none.
//
// Thread-safety: a value; const access from any number of threads.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/forest/features.h"

namespace depthcap::forest {

inline constexpr int32_t kWeightScale = 255;  // a vote's weight: its share * 255, at least 1
inline constexpr uint32_t kMaxModes = 4;      // votes per joint per leaf
inline constexpr uint32_t kMaxLeafVotes = kMaxModes * kJointCount;

// A split: pixels with FeatureValue < threshold go to children[0], others to
// children[1]. A child >= 0 is a node index (always greater than this node's), < 0 the
// leaf ~child.
struct SplitNode {
  DepthFeature feature;
  int32_t threshold = 0;
  int32_t children[2] = {0, 0};
};

struct Vote {
  int16_t dx = 0, dy = 0, dz = 0;  // mm, camera frame (X right, Y up, Z away)
  uint8_t joint = 0;               // a Joint, < kJointCount
  uint8_t weight = 0;              // 1..kWeightScale
  friend bool operator==(const Vote&, const Vote&) = default;
};

struct Tree {
  std::vector<SplitNode> nodes;  // nodes[0] is the root; empty: the tree is one leaf
  // Leaf l's votes are votes[leaf_begin[l] .. leaf_begin[l + 1]), by joint; at most
  // kMaxLeafVotes. leaf_begin has leaf count + 1 entries, the first 0.
  std::vector<uint32_t> leaf_begin{0};
  std::vector<Vote> votes;

  uint32_t leaf_count() const { return static_cast<uint32_t>(leaf_begin.size() - 1); }
};

struct Forest {
  std::vector<Tree> trees;

  // The leaf of `tree` that person pixel `x` of `p` reaches.
  uint32_t Leaf(const Tree& tree, const DepthPatch& p, const ProbeOrigin& x) const;
};

}  // namespace depthcap::forest
