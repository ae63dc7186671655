#include "lib/skeleton/forward_hand.h"

#include <algorithm>
#include <limits>

#include "lib/skeleton/body_image.h"

namespace depthcap::skeleton_internal {
namespace {

// 255 where the body is above the hip row and nearer than `limit_mm`.
cv::Mat NearPixels(const DepthFrame& frame, const cv::Mat& body, int hip_row, float limit_mm) {
  cv::Mat near = cv::Mat::zeros(body.size(), CV_8U);
  const int rows = std::min(hip_row, frame.height);
  for (int v = 0; v < rows; ++v) {
    const auto* in = body.ptr<uint8_t>(v);
    auto* out = near.ptr<uint8_t>(v);
    for (int u = 0; u < frame.width; ++u) {
      const uint16_t z = frame.at(u, v);
      if (in[u] != 0 && z != 0 && static_cast<float>(z) < limit_mm) out[u] = 255;
    }
  }
  return near;
}

// The pixel of blob `label` nearest the camera (every blob pixel has a depth).
Point2 NearestOf(const DepthFrame& frame, const Components& blobs, int label) {
  const cv::Rect box = blobs.box[static_cast<size_t>(label)];
  uint16_t best = std::numeric_limits<uint16_t>::max();
  Point2 at{static_cast<float>(box.x), static_cast<float>(box.y)};
  for (int v = box.y; v < box.y + box.height; ++v) {
    const auto* row = blobs.labels.ptr<int>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      const uint16_t z = frame.at(u, v);
      if (row[u] == label && z < best) best = z, at = Point2{static_cast<float>(u), static_cast<float>(v)};
    }
  }
  return at;
}

bool Take(const ForwardBlob& blob, LimbJoints* arm) {
  if (arm->end_confidence >= 1.0f) return false;
  arm->end = blob.nearest;
  arm->end_confidence = 1.0f;
  arm->middle_confidence = 0.5f;
  return true;
}

}  // namespace

std::vector<ForwardBlob> FindForwardBlobs(const DepthFrame& frame, const cv::Mat& body, const Torso& torso,
                                          float torso_depth_mm, int min_area, const SkeletonOptions& options) {
  if (options.tuning.forward_hand_mm <= 0 || torso_depth_mm <= options.tuning.forward_hand_mm) return {};
  const float limit = torso_depth_mm - options.tuning.forward_hand_mm;
  const Components blobs = LabelComponents(NearPixels(frame, body, torso.hip_row, limit));
  std::vector<int> labels;
  for (int i = 1; i <= blobs.count(); ++i) {
    if (blobs.area[static_cast<size_t>(i)] >= min_area) labels.push_back(i);
  }
  std::sort(labels.begin(), labels.end(),
            [&](int a, int b) { return blobs.area[static_cast<size_t>(a)] > blobs.area[static_cast<size_t>(b)]; });
  if (labels.size() > 2) labels.resize(2);
  std::vector<ForwardBlob> out;
  for (int label : labels) {
    const cv::Rect box = blobs.box[static_cast<size_t>(label)];
    const double centre_u = box.x + 0.5 * box.width;
    out.push_back({NearestOf(frame, blobs, label), centre_u < torso.centre.u});
  }
  return out;
}

ForwardArms TakeForwardHands(const std::vector<ForwardBlob>& blobs, const SkeletonOptions& options, Limbs* limbs) {
  ForwardArms took;
  if (blobs.size() >= 2) {
    for (const ForwardBlob& b : {blobs[0], blobs[1]}) {
      bool& side = b.left_side ? took.left : took.right;
      if (!side) side = Take(b, b.left_side ? &limbs->left_arm : &limbs->right_arm);
    }
    return took;
  }
  if (blobs.empty()) return took;
  const bool to_left = !options.right_handed;
  (to_left ? took.left : took.right) = Take(blobs[0], to_left ? &limbs->left_arm : &limbs->right_arm);
  return took;
}

}  // namespace depthcap::skeleton_internal
