// LabelDepthRegions and FillSmallHoles against brute-force oracles on random masks
// and depths: breadth-first search over the same neighbour rule, and OpenCV's
// connected components for the holes.
#include <algorithm>
#include <cstdlib>
#include <deque>
#include <vector>

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include "lib/segment/components.h"
#include "tests/support/set_pixels_box.h"

namespace depthcap {
namespace {

// xorshift32, so every platform draws the same scenes.
struct Rng {
  uint32_t s;
  uint32_t Next() {
    s ^= s << 13, s ^= s >> 17, s ^= s << 5;
    return s;
  }
  int Below(int n) { return static_cast<int>(Next() % static_cast<uint32_t>(n)); }
};

// Blobs of candidates at a few depths with noise, dropouts and sharp depth steps, so
// regions touch, split by depth and leave holes of every size.
void RandomScene(uint32_t seed, int w, int h, DepthFrame* frame, Mask* mask) {
  Rng rng{seed * 2654435761u + 1};
  *frame = DepthFrame(w, h, Intrinsics::KinectV1(w, h));
  *mask = Mask(w, h);
  const int blobs = 2 + rng.Below(6);
  for (int b = 0; b < blobs; ++b) {
    const int cu = rng.Below(w), cv = rng.Below(h), ru = 2 + rng.Below(w / 3), rv = 2 + rng.Below(h / 3);
    const int z0 = 800 + rng.Below(4000);
    for (int v = std::max(0, cv - rv); v < std::min(h, cv + rv); ++v)
      for (int u = std::max(0, cu - ru); u < std::min(w, cu + ru); ++u) {
        if (rng.Below(100) < 12) continue;  // holes and ragged edges
        frame->at(u, v) = static_cast<uint16_t>(z0 + rng.Below(rng.Below(10) == 0 ? 400 : 30));
        mask->at(u, v) = 1;
      }
  }
}

// The regions by breadth-first search: the same 8-neighbour depth rule, numbered by
// their first pixel in scan order.
RegionLabels BruteForceRegions(const DepthFrame& f, const Mask& m, const DepthContinuity& c) {
  RegionLabels out;
  out.label.assign(f.depth_mm.size(), -1);
  auto together = [&](int u, int v, int u2, int v2) {
    const double z = f.at(u, v), z2 = f.at(u2, v2);
    const double zmax = std::max(z, z2);
    const double bin_z = (static_cast<double>(static_cast<int>(zmax) / 16 * 16) + 15) * 0.001;
    const double tol = std::min(65535.0, c.base_mm + c.per_m2_mm * bin_z * bin_z);
    return std::abs(z - z2) <= static_cast<double>(static_cast<uint16_t>(tol));
  };
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      if (!m.at(u, v) || out.label[f.index(u, v)] >= 0) continue;
      const int32_t r = static_cast<int32_t>(out.regions.size());
      out.regions.push_back(Region{0, u, v, u, v, 0});
      std::deque<std::pair<int, int>> queue{{u, v}};
      out.label[f.index(u, v)] = r;
      while (!queue.empty()) {
        const auto [qu, qv] = queue.front();
        queue.pop_front();
        Region& reg = out.regions.back();
        ++reg.pixel_count, reg.depth_sum_mm += f.at(qu, qv);
        reg.min_u = std::min(reg.min_u, qu), reg.max_u = std::max(reg.max_u, qu);
        reg.min_v = std::min(reg.min_v, qv), reg.max_v = std::max(reg.max_v, qv);
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int nu = qu + du, nv = qv + dv;
            if (nu < 0 || nv < 0 || nu >= f.width || nv >= f.height || !m.at(nu, nv)) continue;
            if (out.label[f.index(nu, nv)] >= 0 || !together(qu, qv, nu, nv)) continue;
            out.label[f.index(nu, nv)] = r;
            queue.emplace_back(nu, nv);
          }
      }
    }
  return out;
}

// FillSmallHoles's contract through OpenCV's 4-connected components.
size_t OpenCvFillSmallHoles(Mask& mask, int min_u, int min_v, int max_u, int max_v, size_t max_hole_px) {
  const int w = max_u - min_u + 1, h = max_v - min_v + 1;
  if (w < 3 || h < 3 || max_hole_px == 0) return 0;
  cv::Mat background(h, w, CV_8U);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) background.at<uint8_t>(v, u) = mask.at(min_u + u, min_v + v) ? 0 : 1;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(background, labels, stats, centroids, 4, CV_32S);
  size_t filled = 0;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const int c = labels.at<int>(v, u);
      if (c <= 0 || c >= count) continue;
      const int x = stats.at<int>(c, cv::CC_STAT_LEFT), y = stats.at<int>(c, cv::CC_STAT_TOP);
      const bool touches = x == 0 || y == 0 || x + stats.at<int>(c, cv::CC_STAT_WIDTH) == w ||
                           y + stats.at<int>(c, cv::CC_STAT_HEIGHT) == h;
      if (touches || static_cast<size_t>(stats.at<int>(c, cv::CC_STAT_AREA)) > max_hole_px) continue;
      mask.at(min_u + u, min_v + v) = 1;
      ++filled;
    }
  return filled;
}

TEST_CASE("LabelDepthRegions finds the regions a breadth-first search finds", "[segment][components]") {
  const DepthContinuity continuity;
  size_t regions_seen = 0;
  for (uint32_t seed = 1; seed <= 60; ++seed) {
    DepthFrame frame;
    Mask mask;
    RandomScene(seed, 40 + static_cast<int>(seed % 7) * 13, 30 + static_cast<int>(seed % 5) * 11, &frame, &mask);
    const Region box = testing::SetPixelsBox(mask);
    const RegionLabels fast = LabelDepthRegions(frame, mask, continuity, box);
    Region whole_frame;
    whole_frame.max_u = frame.width - 1, whole_frame.max_v = frame.height - 1;
    const RegionLabels over_frame = LabelDepthRegions(frame, mask, continuity, whole_frame);
    const RegionLabels oracle = BruteForceRegions(frame, mask, continuity);
    INFO("seed " << seed);
    REQUIRE(fast.regions.size() == oracle.regions.size());
    CHECK(over_frame.label == oracle.label);  // the box is the frame: labels as the frame's
    // Over the candidates' own box: the same label at every pixel of the frame.
    size_t differ = 0;
    for (int v = 0; v < frame.height; ++v)
      for (int u = 0; u < frame.width; ++u) differ += fast.at(u, v) != oracle.label[frame.index(u, v)];
    CHECK(differ == 0);
    CHECK((fast.min_u == box.min_u && fast.max_u == box.max_u && fast.min_v == box.min_v && fast.max_v == box.max_v));
    CHECK(fast.label.size() ==
          static_cast<size_t>(fast.max_u - fast.min_u + 1) * static_cast<size_t>(fast.max_v - fast.min_v + 1));
    for (size_t r = 0; r < fast.regions.size(); ++r) {
      const Region &a = fast.regions[r], &b = oracle.regions[r];
      CHECK(a.pixel_count == b.pixel_count);
      CHECK(a.depth_sum_mm == b.depth_sum_mm);
      CHECK((a.min_u == b.min_u && a.max_u == b.max_u && a.min_v == b.min_v && a.max_v == b.max_v));
    }
    regions_seen += fast.regions.size();
  }
  CHECK(regions_seen > 200);  // the scenes do split into many regions
}

TEST_CASE("LabelDepthRegions over an empty box labels nothing", "[segment][components]") {
  DepthFrame blank;
  blank.width = 7, blank.height = 5, blank.depth_mm.assign(35, 0);
  const RegionLabels no_labels =
      LabelDepthRegions(blank, Mask(7, 5), DepthContinuity{}, testing::SetPixelsBox(Mask(7, 5)));
  CHECK((no_labels.regions.empty() && no_labels.label.empty() && no_labels.at(3, 2) == -1));
}

TEST_CASE("FillSmallHoles fills what OpenCV's connected components call small holes", "[segment][components]") {
  size_t filled_total = 0;
  for (uint32_t seed = 1; seed <= 80; ++seed) {
    DepthFrame frame;
    Mask mask;
    RandomScene(seed, 30 + static_cast<int>(seed % 9) * 9, 20 + static_cast<int>(seed % 4) * 15, &frame, &mask);
    Rng rng{seed};
    const int u0 = rng.Below(mask.width / 3), v0 = rng.Below(mask.height / 3);
    const int u1 = mask.width - 1 - rng.Below(mask.width / 3), v1 = mask.height - 1 - rng.Below(mask.height / 3);
    const size_t max_hole = static_cast<size_t>(1 + rng.Below(40));
    Mask fast = mask, oracle = mask;
    const size_t filled = FillSmallHoles(fast, u0, v0, u1, v1, max_hole);
    INFO("seed " << seed << " box " << u0 << "," << v0 << " - " << u1 << "," << v1 << " max " << max_hole);
    CHECK(filled == OpenCvFillSmallHoles(oracle, u0, v0, u1, v1, max_hole));
    CHECK(fast.data == oracle.data);
    filled_total += filled;
  }
  CHECK(filled_total > 100);  // holes were found and filled
}

TEST_CASE("FillSmallHoles leaves boxes too small to hold a hole", "[segment][components]") {
  Mask m(5, 5);
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 5; ++u) m.at(u, v) = u != 2 || v != 2;
  Mask copy = m;
  CHECK(FillSmallHoles(copy, 1, 1, 2, 3, 10) == 0);  // 2 wide
  CHECK(copy.data == m.data);
  CHECK(FillSmallHoles(copy, 0, 0, 4, 4, 0) == 0);  // no hole size allowed
  CHECK(FillSmallHoles(copy, 0, 0, 4, 4, 1) == 1);
  CHECK(copy.at(2, 2) == 1);
}

}  // namespace
}  // namespace depthcap
