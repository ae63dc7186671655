#include "lib/skeleton/geodesic.h"

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace depthcap::skeleton_internal {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr float kDiagonal = 1.41421356f;

// The region pixel nearest to `p` (within the box's local coordinates).
Pixel NearestInside(const cv::Mat& local, Pixel p) {
  Pixel best = p;
  long best_d2 = std::numeric_limits<long>::max();
  for (int v = 0; v < local.rows; ++v) {
    const auto* row = local.ptr<uint8_t>(v);
    for (int u = 0; u < local.cols; ++u) {
      if (row[u] == 0) continue;
      const long d2 = static_cast<long>(u - p.u) * (u - p.u) + static_cast<long>(v - p.v) * (v - p.v);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = Pixel{u, v};
      }
    }
  }
  return best;
}

}  // namespace

GeodesicField::GeodesicField(const cv::Mat& region, Pixel source) {
  box_ = cv::boundingRect(region);
  distance_ = cv::Mat(box_.height, box_.width, CV_32F, cv::Scalar(kInfinity));
  parent_ = cv::Mat(box_.height, box_.width, CV_32S, cv::Scalar(-1));
  if (box_.area() == 0) return;
  const cv::Mat local = region(box_);
  const Pixel start = NearestInside(local, Pixel{source.u - box_.x, source.v - box_.y});
  using Entry = std::pair<float, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  distance_.at<float>(start.v, start.u) = 0;
  open.push({0.0f, start.v * box_.width + start.u});
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    const int u = index % box_.width;
    const int v = index / box_.width;
    if (d > distance_.at<float>(v, u)) continue;
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int nu = u + du, nv = v + dv;
        if ((du == 0 && dv == 0) || nu < 0 || nv < 0 || nu >= box_.width || nv >= box_.height) continue;
        if (local.at<uint8_t>(nv, nu) == 0) continue;
        const float nd = d + ((du != 0 && dv != 0) ? kDiagonal : 1.0f);
        if (nd >= distance_.at<float>(nv, nu)) continue;
        distance_.at<float>(nv, nu) = nd;
        parent_.at<int>(nv, nu) = index;
        open.push({nd, nv * box_.width + nu});
      }
    }
  }
}

float GeodesicField::DistanceAt(Pixel p) const {
  if (!box_.contains(cv::Point(p.u, p.v))) return kInfinity;
  return distance_.at<float>(p.v - box_.y, p.u - box_.x);
}

bool GeodesicField::Farthest(const cv::Mat& candidates, Pixel* out) const {
  float best = -1;
  for (int v = 0; v < box_.height; ++v) {
    const auto* cand = candidates.ptr<uint8_t>(v + box_.y) + box_.x;
    const auto* dist = distance_.ptr<float>(v);
    for (int u = 0; u < box_.width; ++u) {
      if (cand[u] == 0 || !std::isfinite(dist[u]) || dist[u] <= best) continue;
      best = dist[u];
      *out = Pixel{u + box_.x, v + box_.y};
    }
  }
  return best >= 0;
}

std::vector<Pixel> GeodesicField::PathFrom(Pixel target) const {
  std::vector<Pixel> path;
  if (!std::isfinite(DistanceAt(target))) return path;
  int index = (target.v - box_.y) * box_.width + (target.u - box_.x);
  while (index >= 0) {
    const int u = index % box_.width, v = index / box_.width;
    path.push_back(Pixel{u + box_.x, v + box_.y});
    index = parent_.at<int>(v, u);
  }
  return path;
}

}  // namespace depthcap::skeleton_internal
