#include "lib/segment/components.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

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

// The largest depth step (mm) still continuous, by depth in 16 mm bins.
std::vector<uint16_t> StepTable(const DepthContinuity& c) {
  std::vector<uint16_t> t(4096);
  for (size_t i = 0; i < t.size(); ++i) {
    const double z = static_cast<double>(i * 16 + 15) * 0.001;
    t[i] = static_cast<uint16_t>(std::min(65535.0, c.base_mm + c.per_m2_mm * z * z));
  }
  return t;
}

}  // namespace

RegionLabels LabelDepthRegions(const DepthFrame& frame, const Mask& candidate, const DepthContinuity& continuity) {
  const int w = frame.width, h = frame.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const std::vector<uint16_t> steps = StepTable(continuity);
  const uint16_t* d = frame.depth_mm.data();
  const uint8_t* m = candidate.data.data();
  RegionLabels out;
  out.label.assign(n, -1);
  int32_t* label = out.label.data();
  DisjointSets sets;
  // First pass: provisional labels from the already visited neighbours W, NW, N, NE.
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      if (!m[i]) continue;
      const uint16_t z = d[i];
      int32_t l = -1;
      auto join = [&](size_t j) {
        if (label[j] < 0) return;
        const uint16_t zj = d[j];
        const uint16_t tol = steps[std::max(z, zj) >> 4];
        if ((z > zj ? z - zj : zj - z) > tol) return;
        l = l < 0 ? sets.Find(label[j]) : sets.Union(l, label[j]);
      };
      if (u > 0) join(i - 1);
      if (v > 0) {
        const size_t up = i - static_cast<size_t>(w);
        if (u > 0) join(up - 1);
        join(up);
        if (u + 1 < w) join(up + 1);
      }
      label[i] = l < 0 ? sets.Add() : l;
    }
  }
  // Second pass: final labels numbered in scan order, and the regions' statistics.
  std::vector<int32_t> region_of(sets.size(), -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      if (label[i] < 0) continue;
      const size_t root = static_cast<size_t>(sets.Find(label[i]));
      if (region_of[root] < 0) {
        region_of[root] = static_cast<int32_t>(out.regions.size());
        out.regions.push_back(Region{0, u, v, u, v, 0});
      }
      const int32_t r = region_of[root];
      label[i] = r;
      Region& reg = out.regions[static_cast<size_t>(r)];
      ++reg.pixel_count;
      reg.min_u = std::min(reg.min_u, u), reg.max_u = std::max(reg.max_u, u);
      reg.min_v = std::min(reg.min_v, v), reg.max_v = std::max(reg.max_v, v);
      reg.depth_sum_mm += d[i];
    }
  }
  return out;
}

size_t FillSmallHoles(Mask& mask, int min_u, int min_v, int max_u, int max_v, size_t max_hole_px) {
  const int w = max_u - min_u + 1, h = max_v - min_v + 1;
  if (w < 3 || h < 3 || max_hole_px == 0) return 0;
  cv::Mat background(h, w, CV_8U);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) background.at<uint8_t>(v, u) = mask.at(min_u + u, min_v + v) ? 0 : 1;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4, CV_32S);
  std::vector<bool> fill(static_cast<size_t>(count), false);
  for (int c = 1; c < count; ++c) {
    const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
    const int cw = stats.at<int>(c, cv::CC_STAT_WIDTH), ch = stats.at<int>(c, cv::CC_STAT_HEIGHT);
    const bool touches = x == 0 || y == 0 || x + cw == w || y + ch == h;
    const size_t area = static_cast<size_t>(stats.at<int>(c, cv::CC_STAT_AREA));
    fill[static_cast<size_t>(c)] = !touches && area <= max_hole_px;
  }
  size_t filled = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const int c = labels.at<int>(v, u);
      if (c <= 0 || !fill[static_cast<size_t>(c)]) continue;
      mask.at(min_u + u, min_v + v) = 1;
      ++filled;
    }
  }
  return filled;
}

}  // namespace depthcap
