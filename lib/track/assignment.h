// Gated optimal assignment of a few rows (tracks) to a few columns (detections).
//
// Among the pairs whose cost is at most `gate`, chooses a one-to-one matching that
// first has as many pairs as possible and then, among those, the smallest sum of
// costs. Rows and columns left out stay unmatched. Solved exactly by the Hungarian
// method (shortest augmenting paths with potentials) on a square matrix of at most
// kMaxAssignSize, padded with "no pair" entries; O(n^3), no allocation.
//
// Deterministic: the same matrix gives the same matching on every machine (plain
// double arithmetic, a fixed visiting order). When two matchings tie exactly, which
// one is returned is fixed but unspecified.
// Thread-safety: pure functions.
#pragma once

#include <array>
#include <cstddef>

namespace depthcap {

inline constexpr size_t kMaxAssignSize = 6;
inline constexpr int kUnassigned = -1;

// A rows x cols matrix of non-negative costs (any unit; the tracker's: mm). Entries
// that are not finite, or above the gate, never pair.
struct CostMatrix {
  size_t rows = 0;  // at most kMaxAssignSize
  size_t cols = 0;  // at most kMaxAssignSize
  std::array<double, kMaxAssignSize * kMaxAssignSize> cost{};

  double& at(size_t r, size_t c) { return cost[r * kMaxAssignSize + c]; }
  double at(size_t r, size_t c) const { return cost[r * kMaxAssignSize + c]; }
};

// For each row, the column it is matched to, or kUnassigned (entries past `rows` are
// kUnassigned too).
using Assignment = std::array<int, kMaxAssignSize>;

// REQUIRES: rows, cols <= kMaxAssignSize; gate finite and >= 0.
Assignment AssignGated(const CostMatrix& m, double gate);

}  // namespace depthcap
