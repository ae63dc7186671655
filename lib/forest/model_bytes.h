// The forest's byte format, version 2, every integer little-endian:
//
//   "DCFOREST"             8 bytes, the magic
//   u32 version            2 (the features' off-person probes read behind the pixel,
//                          features.h; version 1's read a fixed 10000 mm, and its
//                          thresholds mean something else: refused, train it again)
//   u32 joints             15 (kJointCount)
//   u32 trees              1..64
//   per tree:
//     u32 nodes, leaves, votes  nodes <= 2^24; leaves = nodes + 1; votes <= leaves * 60
//     nodes x (i32 ux, uy, vx, vy, threshold, left, right)
//     leaves x u8             the leaf's vote count, <= 60; they sum to `votes`
//     votes x (i16 dx, dy, dz, u8 joint, u8 weight)   leaf by leaf; within a leaf by
//                             joint (< 15); weight >= 1
//   u64 check              FNV-1a 64 of every byte before it
//
// A child >= 0 is a node index greater than its parent's, < 0 the leaf ~child; so a
// tree that loads is a tree (every walk ends at a leaf in at most `nodes` steps).
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/status.h"
#include "lib/forest/forest.h"

namespace depthcap::forest {

inline constexpr uint32_t kModelVersion = 2;

std::vector<uint8_t> SerializeForest(const Forest& forest);

// The forest in `bytes`; Corruption naming what is wrong (the magic, a truncated
// tree, a child out of range, a vote's joint or weight, trailing bytes, the check), NotSupported
// for another version or joint count. Never crashes on any input.
Result<Forest> ParseForest(const std::vector<uint8_t>& bytes);

// FNV-1a 64 of `n` bytes.
uint64_t Fnv1a64(const uint8_t* data, size_t n);

}  // namespace depthcap::forest
