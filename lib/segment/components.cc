#include "lib/segment/components.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

namespace depthcap {
namespace {

// Union-find over pixel indices, with path halving.
class DisjointSets {
 public:
  explicit DisjointSets(size_t n) : parent_(n) {
    for (size_t i = 0; i < n; ++i) parent_[i] = static_cast<int32_t>(i);
  }
  int32_t Find(int32_t x) {
    while (parent_[static_cast<size_t>(x)] != x) {
      const size_t ux = static_cast<size_t>(x);
      parent_[ux] = parent_[static_cast<size_t>(parent_[ux])];
      x = parent_[ux];
    }
    return x;
  }
  void Union(int32_t a, int32_t b) {
    a = Find(a), b = Find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[static_cast<size_t>(a)] = b;
  }

 private:
  std::vector<int32_t> parent_;
};

bool Continuous(uint16_t a, uint16_t b, const DepthContinuity& c) {
  const float z = static_cast<float>(std::max(a, b)) * 0.001f;
  const float tol = static_cast<float>(c.base_mm) + static_cast<float>(c.per_m2_mm) * z * z;
  const int diff = a > b ? a - b : b - a;
  return static_cast<float>(diff) <= tol;
}

}  // namespace

RegionLabels LabelDepthRegions(const DepthFrame& frame, const Mask& candidate,
                               const DepthContinuity& continuity) {
  const int w = frame.width, h = frame.height;
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  DisjointSets sets(n);
  const auto& d = frame.depth_mm;
  const auto& m = candidate.data;
  auto join = [&](size_t i, size_t j) {
    if (m[j] && Continuous(d[i], d[j], continuity))
      sets.Union(static_cast<int32_t>(i), static_cast<int32_t>(j));
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = frame.index(u, v);
      if (!m[i]) continue;
      if (u > 0) join(i, i - 1);
      if (v == 0) continue;
      const size_t up = i - static_cast<size_t>(w);
      join(i, up);
      if (u > 0) join(i, up - 1);
      if (u + 1 < w) join(i, up + 1);
    }
  }
  RegionLabels out;
  out.label.assign(n, -1);
  std::vector<int32_t> root_to_region(n, -1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const size_t i = frame.index(u, v);
      if (!m[i]) continue;
      const size_t root = static_cast<size_t>(sets.Find(static_cast<int32_t>(i)));
      if (root_to_region[root] < 0) {
        root_to_region[root] = static_cast<int32_t>(out.regions.size());
        out.regions.push_back(Region{0, u, v, u, v, 0});
      }
      const int32_t r = root_to_region[root];
      out.label[i] = r;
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
