#include "lib/skeleton/joint_depth.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace depthcap::skeleton_internal {
namespace {

float Median(std::vector<uint16_t>* depths) {
  auto middle = depths->begin() + static_cast<long>(depths->size() / 2);
  std::nth_element(depths->begin(), middle, depths->end());
  return static_cast<float>(*middle);
}

void CollectDepths(const DepthFrame& frame, const cv::Mat& body, int cu, int cv_, int radius,
                   std::vector<uint16_t>* out) {
  out->clear();
  const int u0 = std::max(0, cu - radius), u1 = std::min(frame.width - 1, cu + radius);
  const int v0 = std::max(0, cv_ - radius), v1 = std::min(frame.height - 1, cv_ + radius);
  for (int v = v0; v <= v1; ++v) {
    const auto* row = body.ptr<uint8_t>(v);
    for (int u = u0; u <= u1; ++u) {
      const uint16_t z = frame.at(u, v);
      if (row[u] != 0 && z != 0) out->push_back(z);
    }
  }
}

}  // namespace

float RobustDepthAt(const DepthFrame& frame, const cv::Mat& body, Point2 p, int radius) {
  const int cu = static_cast<int>(std::lround(p.u));
  const int cv_ = static_cast<int>(std::lround(p.v));
  std::vector<uint16_t> depths;
  for (int r = std::max(1, radius); r <= 8 * std::max(1, radius); r *= 2) {
    CollectDepths(frame, body, cu, cv_, r, &depths);
    if (!depths.empty()) return Median(&depths);
  }
  return 0.0f;
}

float MedianDepthOf(const DepthFrame& frame, const cv::Mat& region) {
  std::vector<uint16_t> depths;
  for (int v = 0; v < frame.height; ++v) {
    const auto* row = region.ptr<uint8_t>(v);
    for (int u = 0; u < frame.width; ++u) {
      if (row[u] != 0 && frame.at(u, v) != 0) depths.push_back(frame.at(u, v));
    }
  }
  return depths.empty() ? 0.0f : Median(&depths);
}

}  // namespace depthcap::skeleton_internal
