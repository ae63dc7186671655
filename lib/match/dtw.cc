#include "lib/match/dtw.h"

#include <algorithm>
#include <cassert>

namespace depthcap {
namespace {

// Squared distance of value v to the interval [lo, hi].
inline uint64_t BoxTerm(uint16_t v, uint16_t lo, uint16_t hi) {
  const uint64_t d = v < lo ? static_cast<uint64_t>(lo - v) : v > hi ? static_cast<uint64_t>(v - hi) : 0;
  return d * d;
}

// The cell's cost when it is inside the matrix and the band, else kDtwInfinity.
uint64_t AdmissibleCost(const SequenceView& a, const SequenceView& b, int band, long i, long j) {
  if (i < 0 || j < 0 || static_cast<size_t>(i) >= a.length || static_cast<size_t>(j) >= b.length) return kDtwInfinity;
  const ColumnRange r = BandRange(static_cast<size_t>(i), a.length, b.length, band);
  if (static_cast<size_t>(j) < r.lo || static_cast<size_t>(j) > r.hi) return kDtwInfinity;
  return FrameCost(a.frame(static_cast<size_t>(i)), b.frame(static_cast<size_t>(j)), a.dim);
}

void RowRanges(size_t n, size_t m, int band, std::vector<ColumnRange>* out) {
  out->resize(n);
  for (size_t i = 0; i < n; ++i) (*out)[i] = BandRange(i, n, m, band);
}

// The rows whose band holds each column j (a contiguous interval, as row ranges are
// non-decreasing and cover every column).
void ColumnRanges(const std::vector<ColumnRange>& rows, size_t m, std::vector<ColumnRange>* out) {
  // Row ranges are non-decreasing in both ends, so a column's first row is the first
  // whose range reaches it, and its last row the last that starts at or before it.
  out->resize(m);
  size_t first = 0, last = 0;
  for (size_t j = 0; j < m; ++j) {
    while (rows[first].hi < j) ++first;
    while (last + 1 < rows.size() && rows[last + 1].lo <= j) ++last;
    (*out)[j] = {first, last};
  }
}

// Per-dimension min and max of seq over windows[k] (non-decreasing ends): by
// monotonic deques, O((windows + seq.length) * dim), or for narrow windows directly.
void Envelope(const SequenceView& seq, const std::vector<ColumnRange>& windows, DtwWorkspace* ws) {
  const size_t count = windows.size();
  const size_t dim = seq.dim;
  ws->lower.resize(count * dim);
  ws->upper.resize(count * dim);
  size_t widest = 0;
  for (const ColumnRange& w : windows) widest = std::max(widest, w.hi - w.lo + 1);
  if (widest <= 16) {
    // Narrow windows (a band): a direct scan, dimensions innermost (contiguous,
    // vectorised), is cheaper than the deques' bookkeeping.
    for (size_t k = 0; k < count; ++k) {
      uint16_t* lo = ws->lower.data() + k * dim;
      uint16_t* hi = ws->upper.data() + k * dim;
      std::copy(seq.frame(windows[k].lo), seq.frame(windows[k].lo) + dim, lo);
      std::copy(seq.frame(windows[k].lo), seq.frame(windows[k].lo) + dim, hi);
      for (size_t f = windows[k].lo + 1; f <= windows[k].hi; ++f) {
        const uint16_t* v = seq.frame(f);
        for (size_t d = 0; d < dim; ++d) {
          lo[d] = std::min(lo[d], v[d]);
          hi[d] = std::max(hi[d], v[d]);
        }
      }
    }
    return;
  }
  ws->deque_max.resize(seq.length);
  ws->deque_min.resize(seq.length);
  for (size_t d = 0; d < dim; ++d) {
    size_t max_head = 0, max_tail = 0, min_head = 0, min_tail = 0, next = 0;
    for (size_t k = 0; k < count; ++k) {
      for (; next <= windows[k].hi; ++next) {
        const uint16_t v = seq.frame(next)[d];
        while (max_tail > max_head && seq.frame(ws->deque_max[max_tail - 1])[d] <= v) --max_tail;
        ws->deque_max[max_tail++] = next;
        while (min_tail > min_head && seq.frame(ws->deque_min[min_tail - 1])[d] >= v) --min_tail;
        ws->deque_min[min_tail++] = next;
      }
      while (ws->deque_max[max_head] < windows[k].lo) ++max_head;
      while (ws->deque_min[min_head] < windows[k].lo) ++min_head;
      ws->upper[k * dim + d] = seq.frame(ws->deque_max[max_head])[d];
      ws->lower[k * dim + d] = seq.frame(ws->deque_min[min_head])[d];
    }
  }
}

// sum over k of the distance of frames[k] to the envelope box k.
uint64_t EnvelopeBound(const SequenceView& frames, const std::vector<uint16_t>& lower,
                       const std::vector<uint16_t>& upper, std::vector<uint64_t>* per_frame) {
  uint64_t total = 0;
  if (per_frame) per_frame->resize(frames.length);
  for (size_t k = 0; k < frames.length; ++k) {
    uint64_t term = 0;
    const uint16_t* f = frames.frame(k);
    const uint16_t* lo = lower.data() + k * frames.dim;
    const uint16_t* hi = upper.data() + k * frames.dim;
    for (size_t d = 0; d < frames.dim; ++d) term += BoxTerm(f[d], lo[d], hi[d]);
    if (per_frame) (*per_frame)[k] = term;
    total = SaturatingAdd(total, term);
  }
  return total;
}

// The DP of PrunedDtw given ws->ranges (row ranges) and ws->rest_lb.
uint64_t PrunedCore(const SequenceView& a, const SequenceView& b, uint64_t best_so_far, DtwWorkspace* ws,
                    DtwStats* stats) {
  const size_t n = a.length, m = b.length;
  ws->rows.resize(2 * m);
  uint64_t* prev = ws->rows.data();
  uint64_t* cur = ws->rows.data() + m;
  long prev_first = 0, prev_last = -1;  // alive cells of the previous row
  long prev_lo = 0, prev_hi = -1;       // written cells of the previous row
  uint64_t cells = 0;
  for (size_t i = 0; i < n; ++i) {
    const ColumnRange r = ws->ranges[i];
    const long start = i == 0 ? static_cast<long>(r.lo) : std::max(static_cast<long>(r.lo), prev_first);
    long first = -1, last = -1, j = start;
    uint64_t left = kDtwInfinity;
    for (; j <= static_cast<long>(r.hi); ++j) {
      if (j > prev_last + 1 && left == kDtwInfinity && !(i == 0 && j == 0)) break;
      uint64_t pred = left;
      if (i == 0 && j == 0) pred = 0;
      if (j >= prev_lo && j <= prev_hi) pred = std::min(pred, prev[j]);
      if (j - 1 >= prev_lo && j - 1 <= prev_hi) pred = std::min(pred, prev[j - 1]);
      uint64_t v = kDtwInfinity;
      if (pred != kDtwInfinity) {
        ++cells;
        v = SaturatingAdd(pred, FrameCost(a.frame(i), b.frame(static_cast<size_t>(j)), a.dim));
        if (SaturatingAdd(v, ws->rest_lb[i]) >= best_so_far) v = kDtwInfinity;
      }
      cur[j] = v;
      left = v;
      if (v != kDtwInfinity) {
        if (first < 0) first = j;
        last = j;
      }
    }
    if (first < 0) {
      if (stats) stats->cells += cells;
      return kDtwInfinity;
    }
    std::swap(prev, cur);
    prev_first = first;
    prev_last = last;
    prev_lo = start;
    prev_hi = j - 1;
  }
  if (stats) stats->cells += cells;
  const long end = static_cast<long>(m) - 1;
  return end >= prev_lo && end <= prev_hi ? prev[end] : kDtwInfinity;
}

// ws->ranges and ws->rest_lb for a against b; returns LB_Keogh.
uint64_t PrepareRows(const SequenceView& a, const SequenceView& b, int band, DtwWorkspace* ws) {
  const uint64_t lb = LbKeogh(a, b, band, ws, &ws->row_bounds);
  ws->rest_lb.assign(a.length, 0);
  for (size_t i = a.length - 1; i > 0; --i) ws->rest_lb[i - 1] = SaturatingAdd(ws->rest_lb[i], ws->row_bounds[i]);
  return lb;
}

// a's envelope over the rows whose band holds each of m columns, into
// ws->reverse_lower/upper (what LbKeoghReverse compares b's frames with).
void ReverseEnvelope(const SequenceView& a, size_t m, int band, DtwWorkspace* ws) {
  RowRanges(a.length, m, band, &ws->ranges);
  ColumnRanges(ws->ranges, m, &ws->columns);
  Envelope(a, ws->columns, ws);
  ws->reverse_lower.swap(ws->lower);
  ws->reverse_upper.swap(ws->upper);
}

}  // namespace

uint64_t FrameCost(const uint16_t* a, const uint16_t* b, size_t dim) {
  // |a - b| fits in uint16 and its square in uint32 (<= 4294836225); the sum is kept
  // in uint64. A 16 x 16 -> 32-bit widening product, which vectorises well
  // (pmullw/pmulhuw on x86-64, umull on arm64).
  uint64_t sum = 0;
  for (size_t d = 0; d < dim; ++d) {
    const uint16_t diff = static_cast<uint16_t>(a[d] > b[d] ? a[d] - b[d] : b[d] - a[d]);
    sum += static_cast<uint32_t>(diff) * static_cast<uint32_t>(diff);
  }
  return sum;
}

ColumnRange BandRange(size_t i, size_t n, size_t m, int band) {
  assert(n >= 1 && m >= 1 && i < n);
  if (band < 0 || n == 1) return {0, m - 1};
  const uint64_t n1 = n - 1, m1 = m - 1;
  const uint64_t radius = std::max<uint64_t>(static_cast<uint64_t>(band), (m1 + 2 * n1 - 1) / (2 * n1));
  const uint64_t centre = i * m1, reach = radius * n1;
  const uint64_t lo = centre <= reach ? 0 : (centre - reach + n1 - 1) / n1;
  const uint64_t hi = std::min<uint64_t>(m1, (centre + reach) / n1);
  return {static_cast<size_t>(lo), static_cast<size_t>(hi)};
}

uint64_t FullDtw(const SequenceView& a, const SequenceView& b, int band) {
  assert(a.dim == b.dim);
  const size_t n = a.length, m = b.length;
  if (n == 0 || m == 0) return kDtwInfinity;
  std::vector<uint64_t> d(n * m, kDtwInfinity);
  for (size_t i = 0; i < n; ++i) {
    const ColumnRange r = BandRange(i, n, m, band);
    for (size_t j = r.lo; j <= r.hi; ++j) {
      uint64_t pred = i == 0 && j == 0 ? 0 : kDtwInfinity;
      if (i > 0) pred = std::min(pred, d[(i - 1) * m + j]);
      if (j > 0) pred = std::min(pred, d[i * m + j - 1]);
      if (i > 0 && j > 0) pred = std::min(pred, d[(i - 1) * m + j - 1]);
      d[i * m + j] = SaturatingAdd(pred, FrameCost(a.frame(i), b.frame(j), a.dim));
    }
  }
  return d[n * m - 1];
}

uint64_t LbKim(const SequenceView& a, const SequenceView& b, int band) {
  const long n = static_cast<long>(a.length), m = static_cast<long>(b.length);
  if (n == 0 || m == 0) return kDtwInfinity;
  uint64_t lb = FrameCost(a.frame(0), b.frame(0), a.dim);
  if (n == 1 && m == 1) return lb;
  lb = SaturatingAdd(lb, FrameCost(a.frame(a.length - 1), b.frame(b.length - 1), a.dim));
  if (n + m <= 6) return lb;
  // The path's second and second-to-last cells: distinct from each other and the ends.
  const uint64_t second =
      std::min({AdmissibleCost(a, b, band, 1, 0), AdmissibleCost(a, b, band, 0, 1), AdmissibleCost(a, b, band, 1, 1)});
  const uint64_t before_last =
      std::min({AdmissibleCost(a, b, band, n - 2, m - 1), AdmissibleCost(a, b, band, n - 1, m - 2),
                AdmissibleCost(a, b, band, n - 2, m - 2)});
  return SaturatingAdd(SaturatingAdd(lb, second), before_last);
}

uint64_t LbKeogh(const SequenceView& a, const SequenceView& b, int band, DtwWorkspace* ws,
                 std::vector<uint64_t>* row_bounds) {
  if (a.length == 0 || b.length == 0) return kDtwInfinity;
  RowRanges(a.length, b.length, band, &ws->ranges);
  Envelope(b, ws->ranges, ws);
  return EnvelopeBound(a, ws->lower, ws->upper, row_bounds);
}

uint64_t LbKeoghReverse(const SequenceView& a, const SequenceView& b, int band, DtwWorkspace* ws) {
  if (a.length == 0 || b.length == 0) return kDtwInfinity;
  ReverseEnvelope(a, b.length, band, ws);
  return EnvelopeBound(b, ws->reverse_lower, ws->reverse_upper, nullptr);
}

uint64_t PrunedDtw(const SequenceView& a, const SequenceView& b, int band, uint64_t best_so_far, DtwWorkspace* ws,
                   DtwStats* stats) {
  assert(a.dim == b.dim);
  if (a.length == 0 || b.length == 0) return kDtwInfinity;
  if (best_so_far == kDtwInfinity) {
    // Nothing to prune against: the bounds could only remove paths whose cost
    // saturates, which are "no better" than infinity either way.
    RowRanges(a.length, b.length, band, &ws->ranges);
    ws->rest_lb.assign(a.length, 0);
  } else {
    PrepareRows(a, b, band, ws);
  }
  return PrunedCore(a, b, best_so_far, ws, stats);
}

size_t NearestByDtw(const SequenceView& query, const std::vector<SequenceView>& candidates, int band,
                    uint64_t* distance, DtwWorkspace* ws, DtwStats* stats) {
  DtwStats local;
  DtwStats& s = stats ? *stats : local;
  uint64_t best = kDtwInfinity;
  size_t best_index = candidates.size();
  size_t reverse_length = 0;  // the candidate length ws->reverse_* was built for (0: none)
  for (size_t k = 0; k < candidates.size(); ++k) {
    const SequenceView& c = candidates[k];
    ++s.pairs;
    if (query.length == 0 || c.length == 0) continue;
    if (LbKim(query, c, band) >= best) {
      ++s.pruned_by_kim;
      continue;
    }
    // The query's envelope depends only on the candidate's length: built once per length.
    if (c.length != reverse_length) {
      ReverseEnvelope(query, c.length, band, ws);
      reverse_length = c.length;
    }
    if (EnvelopeBound(c, ws->reverse_lower, ws->reverse_upper, nullptr) >= best ||
        PrepareRows(query, c, band, ws) >= best) {
      ++s.pruned_by_keogh;
      continue;
    }
    const uint64_t d = PrunedCore(query, c, best, ws, &s);
    if (d == kDtwInfinity) {
      ++s.abandoned;
      continue;
    }
    best = d;
    best_index = k;
  }
  *distance = best;
  return best_index;
}

}  // namespace depthcap

namespace depthcap {

namespace {

// The subsequence recurrence over n x m cells, c(i, j) = cost(i, j).
template <typename Cost>
uint64_t SubsequenceRecurrence(size_t n, size_t m, Cost&& cost, size_t* end, DtwWorkspace* ws) {
  *end = 0;
  if (n == 0 || m == 0) return kDtwInfinity;
  ws->rows.resize(2 * m);
  uint64_t* prev = ws->rows.data();
  uint64_t* cur = ws->rows.data() + m;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < m; ++j) {
      uint64_t pred = i == 0 ? 0 : prev[j];  // a free start anywhere in the first row
      if (j > 0) pred = std::min(pred, cur[j - 1]);
      if (i > 0 && j > 0) pred = std::min(pred, prev[j - 1]);
      cur[j] = SaturatingAdd(pred, cost(i, j));
    }
    std::swap(prev, cur);
  }
  uint64_t best = kDtwInfinity;
  for (size_t j = 0; j < m; ++j) {
    if (prev[j] < best || (j == 0 && prev[0] == kDtwInfinity)) {
      best = prev[j];
      *end = j;
    }
  }
  return best;
}

}  // namespace

uint64_t SubsequenceDtw(const SequenceView& query, const SequenceView& ref, size_t* end, DtwWorkspace* ws) {
  return SubsequenceRecurrence(
      query.length, ref.length, [&](size_t i, size_t j) { return FrameCost(query.frame(i), ref.frame(j), query.dim); },
      end, ws);
}

uint64_t SubsequenceDtwOfCosts(size_t n, size_t m, const uint64_t* const* cost_rows, size_t* end, DtwWorkspace* ws) {
  return SubsequenceRecurrence(
      n, m, [cost_rows](size_t i, size_t j) { return cost_rows[i][j]; }, end, ws);
}

}  // namespace depthcap
