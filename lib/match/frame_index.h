// FrameIndex: k nearest neighbours among per-frame feature vectors (uint16, the
// DTW's frames), by a forest of randomised kd-trees (OpenCV's FLANN) with an exact
// re-ranking of what the trees return, or (checks = kExactChecks) an exhaustive scan.
//
// Distances are squared Euclidean, exact integers (FrameCost in dtw.h). Results are
// sorted by (distance, point index). The trees are approximate: a query may miss a
// true neighbour (recall measured in tests/lib/match and bench/match_bench.cc), never
// returns a distance below the true r-th nearest one's, and every distance it returns
// is exact. With `checks = kExactChecks` the result is BruteForceKnn's. (FLANN's own
// unlimited-checks kd search is not exact, so it is not used for that.)
//
// The index copies the points it is built from. Building seeds FLANN's generator
// (std::srand) with params.seed, so the same points give the same trees every run.
// Thread-safety: Knn on one index from several threads at once is not supported
// (FLANN's search keeps state); build one index per thread or serialise.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

namespace depthcap {

inline constexpr int kExactChecks = -1;

struct FrameIndexParams {
  int trees = 4;      // randomised kd-trees in the forest
  int checks = 128;   // leaves visited per query; kExactChecks = exhaustive scan
  unsigned seed = 1;  // FLANN's random generator, for reproducible trees
};

class FrameIndex {
 public:
  FrameIndex();
  ~FrameIndex();
  FrameIndex(FrameIndex&&) noexcept;
  FrameIndex& operator=(FrameIndex&&) noexcept;

  // (Re)builds over `count` points of `dim` values each, row-major. count == 0 or
  // dim == 0 gives an empty index.
  void Build(const uint16_t* points, size_t count, size_t dim, const FrameIndexParams& params = {});

  size_t size() const;
  size_t dim() const;

  // Up to k nearest points to `query` (dim values): their indices into `indices`
  // and squared distances into `distances` (both with room for k), nearest first.
  // Returns how many were written: min(k, size()) unless the trees find fewer.
  size_t Knn(const uint16_t* query, size_t k, uint32_t* indices, uint64_t* distances) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The exhaustive oracle: the k nearest of `count` points, sorted by (distance, index).
size_t BruteForceKnn(const uint16_t* points, size_t count, size_t dim, const uint16_t* query, size_t k,
                     uint32_t* indices, uint64_t* distances);

}  // namespace depthcap
