// The offset-voting regression forest (Girshick et al. 2011): binary trees whose
// split nodes test one depth-comparison feature against an integer threshold and whose
// leaves hold, per joint, up to `modes` votes: an offset in mm from the pixel's 3D
// point to the joint, and a weight (the share of the leaf's training pixels that lay
// within the vote radius of the joint around that offset, Q12).
//
// Thread-safety: a value; const access from any number of threads.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/forest/features.h"

namespace depthcap::forest {

inline constexpr int kWeightBits = 12;  // vote weights: share * 4096
inline constexpr uint32_t kMaxModes = 4;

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
  uint16_t weight = 0;             // Q12 share; 0 = no vote in this slot
  friend bool operator==(const Vote&, const Vote&) = default;
};

struct Tree {
  std::vector<SplitNode> nodes;  // nodes[0] is the root; empty: the tree is one leaf
  std::vector<Vote> votes;       // leaf l, joint j, mode m: votes[(l * kJointCount + j) * modes + m]
  uint32_t leaf_count = 0;
};

struct Forest {
  uint32_t modes = 2;  // vote slots per joint per leaf, 1..kMaxModes
  std::vector<Tree> trees;

  // The leaf of `tree` that pixel (u, v) of `p` reaches; its depth's reciprocal given.
  uint32_t Leaf(const Tree& tree, const DepthPatch& p, int u, int v, int32_t reciprocal) const;
  // The vote slots of leaf `leaf`, joint `j`: `modes` of them.
  const Vote* Votes(const Tree& tree, uint32_t leaf, size_t j) const {
    return tree.votes.data() + (static_cast<size_t>(leaf) * kJointCount + j) * modes;
  }
};

}  // namespace depthcap::forest
