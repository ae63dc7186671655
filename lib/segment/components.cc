#include "lib/segment/components.h"

#include <algorithm>
#include <cstddef>

namespace depthcap {
namespace {

// Union-find over provisional labels, with path halving.
class DisjointSets {
 public:
  int32_t Add() {
    parent_.push_back(static_cast<int32_t>(parent_.size()));
    return parent_.back();
  }
  int32_t Find(int32_t x) {
    while (parent_[static_cast<size_t>(x)] != x) {
      const size_t ux = static_cast<size_t>(x);
      parent_[ux] = parent_[static_cast<size_t>(parent_[ux])];
      x = parent_[ux];
    }
    return x;
  }
  // Joins the sets of a and b; returns the smaller root.
  int32_t Union(int32_t a, int32_t b) {
    a = Find(a), b = Find(b);
    if (a == b) return a;
    if (a < b) std::swap(a, b);
    parent_[static_cast<size_t>(a)] = b;
    return b;
  }
  size_t size() const { return parent_.size(); }

 private:
  std::vector<int32_t> parent_;
};

// The largest depth step (mm) still continuous, by depth in 16 mm bins; made once per
// thread for the continuity last asked for (frames come with the same one).
const std::vector<uint16_t>& StepTable(const DepthContinuity& c) {
  thread_local DepthContinuity made{-1, -1};
  thread_local std::vector<uint16_t> t(4096);
  if (made.base_mm == c.base_mm && made.per_m2_mm == c.per_m2_mm) return t;
  for (size_t i = 0; i < t.size(); ++i) {
    const double z = static_cast<double>(i * 16 + 15) * 0.001;
    t[i] = static_cast<uint16_t>(std::min(65535.0, c.base_mm + c.per_m2_mm * z * z));
  }
  made = c;
  return t;
}

}  // namespace

uint16_t ContinuityStepMm(const DepthContinuity& c, uint16_t larger_mm) { return StepTable(c)[larger_mm >> 4]; }

RegionLabels LabelDepthRegions(const DepthFrame& frame, const Mask& candidate, const DepthContinuity& continuity,
                               const Region& box) {
  RegionLabels out;
  out.min_u = box.min_u, out.min_v = box.min_v, out.max_u = box.max_u, out.max_v = box.max_v;
  if (box.min_u > box.max_u || box.min_v > box.max_v) return out;
  const int u0 = box.min_u, v0 = box.min_v, u1 = box.max_u, v1 = box.max_v;  // copies: `label` stores may alias ints
  const size_t w = static_cast<size_t>(frame.width), bw = static_cast<size_t>(u1 - u0 + 1);
  const std::vector<uint16_t>& steps = StepTable(continuity);
  out.label.assign(bw * static_cast<size_t>(v1 - v0 + 1), -1);
  DisjointSets sets;
  std::vector<Region> provisional;  // each provisional label's pixels' statistics
  // Each stretch of pixels of one provisional label: where in `label` it starts, its
  // length and its label; the second pass relabels stretch by stretch.
  struct Stretch {
    size_t at;
    int32_t length, label;
  };
  std::vector<Stretch> stretches;
  // First pass: provisional labels from the already visited neighbours W, NW, N, NE,
  // run by run of candidates (none lie outside the box).
  for (int v = v0; v <= v1; ++v) {
    const uint8_t* m = candidate.data.data() + static_cast<size_t>(v) * w;
    // Depths and labels of the row and the row above (for the first row, never read),
    // both indexed by u - u0.
    const uint16_t* d = frame.depth_mm.data() + static_cast<size_t>(v) * w + static_cast<size_t>(u0);
    int32_t* label = out.label.data() + static_cast<size_t>(v - v0) * bw;
    const uint16_t* d_up = v > v0 ? d - w : d;
    const int32_t* label_up = v > v0 ? label - bw : label;
    const int end_u = u1 + 1;
    const ptrdiff_t last_at = u1 - u0;
    for (int u = NextSetInRow(m, u0, end_u), end = u; u < end_u; u = NextSetInRow(m, end, end_u)) {
      end = NextClearInRow(m, u, end_u);
      // The run's pixels come in stretches of one label: each stretch's statistics are
      // added to its label's at once (a depth sum of integers: the same double).
      int32_t stretch = -1, stretch_start = u;
      uint64_t stretch_depth = 0;
      auto add_stretch = [&](int stretch_end) {
        if (stretch < 0) return;
        Region& p = provisional[static_cast<size_t>(stretch)];
        p.pixel_count += static_cast<size_t>(stretch_end - stretch_start);
        p.depth_sum_mm += static_cast<double>(stretch_depth);
        p.min_u = std::min(p.min_u, stretch_start), p.max_u = std::max(p.max_u, stretch_end - 1), p.max_v = v;
        stretches.push_back({static_cast<size_t>(label - out.label.data()) + static_cast<size_t>(stretch_start - u0),
                             stretch_end - stretch_start, stretch});
      };
      for (ptrdiff_t at = u - u0, end_at = end - u0; at < end_at; ++at) {  // pixel u0 + at
        const uint16_t z = d[at];
        int32_t l = -1;  // the root of the set this pixel joins
        // Joins the visited neighbour with label lj and depth zj.
        auto join = [&](const int32_t& lj, const uint16_t& zj) {
          if (lj < 0 || lj == l) return;  // not a candidate, or in this pixel's set already
          const uint16_t tol = steps[std::max(z, zj) >> 4];
          if ((z > zj ? z - zj : zj - z) > tol) return;
          l = l < 0 ? sets.Find(lj) : sets.Union(l, lj);
        };
        if (at > 0) join(label[at - 1], d[at - 1]);
        if (v > v0) {
          if (at > 0) join(label_up[at - 1], d_up[at - 1]);
          join(label_up[at], d_up[at]);
          if (at < last_at) join(label_up[at + 1], d_up[at + 1]);
        }
        const int pu = u0 + static_cast<int>(at);
        if (l < 0) {
          l = sets.Add();
          provisional.push_back(Region{0, pu, v, pu, v, 0});
        }
        label[at] = l;
        if (l != stretch) {
          add_stretch(pu);
          stretch = l, stretch_start = pu, stretch_depth = 0;
        }
        stretch_depth += z;
      }
      add_stretch(end);
    }
  }
  // Each set's root is its smallest label, made at its first pixel in scan order: the
  // regions are numbered in that order, their statistics merged from their labels'.
  std::vector<int32_t> region_of(sets.size());
  for (size_t p = 0; p < sets.size(); ++p) {
    const size_t root = static_cast<size_t>(sets.Find(static_cast<int32_t>(p)));
    const Region& from = provisional[p];
    if (root == p) {
      region_of[p] = static_cast<int32_t>(out.regions.size());
      out.regions.push_back(from);
      continue;
    }
    region_of[p] = region_of[root];
    Region& r = out.regions[static_cast<size_t>(region_of[p])];
    r.pixel_count += from.pixel_count, r.depth_sum_mm += from.depth_sum_mm;  // integers: exact in any order
    r.min_u = std::min(r.min_u, from.min_u), r.max_u = std::max(r.max_u, from.max_u);
    r.min_v = std::min(r.min_v, from.min_v), r.max_v = std::max(r.max_v, from.max_v);
  }
  // Second pass: every candidate's final label (label >= 0 exactly at candidates),
  // a stretch at a time.
  for (const Stretch& s : stretches)
    std::fill_n(out.label.begin() + static_cast<ptrdiff_t>(s.at), s.length, region_of[static_cast<size_t>(s.label)]);
  return out;
}

size_t FillSmallHoles(Mask& mask, int min_u, int min_v, int max_u, int max_v, size_t max_hole_px) {
  const int w = max_u - min_u + 1, h = max_v - min_v + 1;
  if (w < 3 || h < 3 || max_hole_px == 0) return 0;
  // The box's runs of unset pixels, row by row (columns [l, r) of the box), joined into
  // 4-connected sets: two runs of consecutive rows belong together when they share a
  // column. A set touching the box's border is outside; the others are holes.
  struct Run {
    int32_t row, l, r;
  };
  std::vector<Run> runs;
  DisjointSets sets;
  size_t above_begin = 0, above_end = 0;  // the previous row's runs
  for (int y = 0; y < h; ++y) {
    const uint8_t* row =
        &mask.data[static_cast<size_t>(min_v + y) * static_cast<size_t>(mask.width) + static_cast<size_t>(min_u)];
    const size_t begin = runs.size();
    for (int x = NextClearInRow(row, 0, w); x < w;) {
      const int end = NextSetInRow(row, x, w);
      runs.push_back({y, x, end});
      sets.Add();
      x = NextClearInRow(row, end, w);
    }
    // Both rows' runs are in column order: the runs above that end before this one
    // starts meet no later run of this row either.
    size_t first = above_begin;
    for (size_t c = begin; c < runs.size(); ++c) {
      while (first < above_end && runs[first].r <= runs[c].l) ++first;
      for (size_t a = first; a < above_end && runs[a].l < runs[c].r; ++a)
        sets.Union(static_cast<int32_t>(c), static_cast<int32_t>(a));
    }
    above_begin = begin, above_end = runs.size();
  }
  std::vector<size_t> pixels(runs.size(), 0);
  std::vector<uint8_t> outside(runs.size(), 0);
  std::vector<int32_t> root_of(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    const size_t root = static_cast<size_t>(root_of[i] = sets.Find(static_cast<int32_t>(i)));
    pixels[root] += static_cast<size_t>(run.r - run.l);
    outside[root] |= run.row == 0 || run.row == h - 1 || run.l == 0 || run.r == w;
  }
  size_t filled = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    const size_t root = static_cast<size_t>(root_of[i]);
    if (outside[root] || pixels[root] > max_hole_px) continue;
    const Run& run = runs[i];
    uint8_t* row =
        &mask.data[static_cast<size_t>(min_v + run.row) * static_cast<size_t>(mask.width) + static_cast<size_t>(min_u)];
    std::fill(row + run.l, row + run.r, uint8_t{1});
    filled += static_cast<size_t>(run.r - run.l);
  }
  return filled;
}

}  // namespace depthcap
