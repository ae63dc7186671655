// Dynamic time warping over sequences of integer feature vectors (paper eq. 8).
//
//   D(i, j) = c(i, j) + min(D(i-1, j), D(i, j-1), D(i-1, j-1)),  D(0, 0) = c(0, 0),
//   distance = D(n-1, m-1),  c(i, j) = sum_d (a_i[d] - b_j[d])^2  (exact, uint64).
//
// Row i is the query's frame i (a, length n), column j the reference's frame j (b,
// length m). All sums saturate at kDtwInfinity, so no input overflows: a distance
// equal to kDtwInfinity means "no admissible path" or "at least 2^64 - 1". Without
// saturation a distance is exact while (n + m) * dim * 65535^2 < 2^64, i.e. for
// (n + m) * dim < 2^32.
//
// Sakoe-Chiba band: `band` is a radius in reference frames around the scaled diagonal
// (j = i (m-1)/(n-1)); cell (i, j) is admissible when |j (n-1) - i (m-1)| <= R (n-1),
// R = max(band, ceil((m-1) / (2 (n-1)))) so that a path always exists. band < 0: no
// band. The same BandRange() is used by every function here, so the oracle and the
// pruned search agree on the admissible cells.
//
// Thread-safety: pure functions; a DtwWorkspace belongs to one thread.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace depthcap {

inline constexpr uint64_t kDtwInfinity = std::numeric_limits<uint64_t>::max();
inline constexpr int kNoBand = -1;

// A non-owning view of `length` frames of `dim` uint16 values each, row-major.
// The data must outlive the view.
struct SequenceView {
  const uint16_t* data = nullptr;
  size_t length = 0;
  size_t dim = 0;
  const uint16_t* frame(size_t i) const { return data + i * dim; }
};

// Saturating a + b.
inline uint64_t SaturatingAdd(uint64_t a, uint64_t b) { return a > kDtwInfinity - b ? kDtwInfinity : a + b; }

// c(i, j): squared Euclidean distance of two dim-long frames (exact; < dim * 2^32).
uint64_t FrameCost(const uint16_t* a, const uint16_t* b, size_t dim);

// The admissible columns [lo, hi] of row i (see the band above).
// REQUIRES: n >= 1, m >= 1, i < n.
struct ColumnRange {
  size_t lo = 0;
  size_t hi = 0;
};
ColumnRange BandRange(size_t i, size_t n, size_t m, int band);

// The test oracle: eq. (8) over the whole (n x m) matrix, cells outside the band
// infinite. kDtwInfinity when either sequence is empty.
// REQUIRES: a.dim == b.dim.
uint64_t FullDtw(const SequenceView& a, const SequenceView& b, int band = kNoBand);

// Counters for the benchmark and the reports.
struct DtwStats {
  uint64_t pairs = 0;            // candidate sequences considered
  uint64_t pruned_by_kim = 0;    // rejected by LB_Kim
  uint64_t pruned_by_keogh = 0;  // rejected by LB_Keogh (either direction)
  uint64_t abandoned = 0;        // DTW started and abandoned
  uint64_t cells = 0;            // DTW cells whose cost c(i, j) was computed
};

// Scratch memory, reused between calls to avoid allocation per query.
struct DtwWorkspace {
  std::vector<uint64_t> rows;                          // two DP rows
  std::vector<uint64_t> rest_lb;                       // lower bound of the rows after i
  std::vector<uint16_t> lower, upper;                  // an envelope, length x dim
  std::vector<uint16_t> reverse_lower, reverse_upper;  // the query's, for LB_Keogh reversed
  std::vector<uint64_t> row_bounds;                    // LB_Keogh's term per row
  std::vector<size_t> deque_max, deque_min;
  std::vector<ColumnRange> ranges, columns;
};

// LB_Kim (first/last cells, and their neighbours for n + m > 6): <= FullDtw(a, b, band).
uint64_t LbKim(const SequenceView& a, const SequenceView& b, int band);

// LB_Keogh of a against b's band envelope: for each row i, the distance of a_i to the
// box [min, max] of b over BandRange(i). <= FullDtw(a, b, band).
// `row_bounds` (optional, length n) receives each row's term.
uint64_t LbKeogh(const SequenceView& a, const SequenceView& b, int band, DtwWorkspace* ws,
                 std::vector<uint64_t>* row_bounds = nullptr);

// LB_Keogh the other way: each column j of b against a's envelope over the rows
// whose band holds j. <= FullDtw(a, b, band).
uint64_t LbKeoghReverse(const SequenceView& a, const SequenceView& b, int band, DtwWorkspace* ws);

// DTW with early abandoning: returns FullDtw(a, b, band) when it is < best_so_far,
// and kDtwInfinity otherwise (then the true distance is >= best_so_far). Cells whose
// prefix cost plus the LB_Keogh of the remaining rows reaches best_so_far are pruned,
// and the row is abandoned when all of its cells are. `stats` may be null.
uint64_t PrunedDtw(const SequenceView& a, const SequenceView& b, int band, uint64_t best_so_far, DtwWorkspace* ws,
                   DtwStats* stats = nullptr);

// The 1-NN of `query` among `candidates` by DTW with the band: LB_Kim, then both
// LB_Keoghs, then PrunedDtw against the best so far. Returns the index of the
// smallest distance (the lowest index on ties) and writes it to *distance; returns
// candidates.size() (and kDtwInfinity) when there are none or none is finite.
size_t NearestByDtw(const SequenceView& query, const std::vector<SequenceView>& candidates, int band,
                    uint64_t* distance, DtwWorkspace* ws, DtwStats* stats = nullptr);

}  // namespace depthcap

namespace depthcap {

// Subsequence DTW (open begin and end in the reference): the minimum over every
// reference span [s, e] of FullDtw(query, ref[s..e]) without a band, and in *end the
// span's last frame (the lowest e on ties). kDtwInfinity (and *end = 0) when either
// is empty. O(n m dim) time, O(m) memory in `ws`.
uint64_t SubsequenceDtw(const SequenceView& query, const SequenceView& ref, size_t* end, DtwWorkspace* ws);

// The same over precomputed costs: cost_rows[i][j] = c(i, j) for the query's frame i
// (i < n) and the reference's frame j (j < m): a caller matching a sliding window
// keeps each live frame's costs while it is in the window.
uint64_t SubsequenceDtwOfCosts(size_t n, size_t m, const uint64_t* const* cost_rows, size_t* end, DtwWorkspace* ws);

}  // namespace depthcap
