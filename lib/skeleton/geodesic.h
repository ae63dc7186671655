// Internal to lib/skeleton: shortest paths inside a region (8-connected steps of 1
// and sqrt 2 pixels), the distance a limb's tip lies from its root along the body.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "lib/skeleton/body_image.h"

namespace depthcap::skeleton_internal {

class GeodesicField {
 public:
  // Distances from `source` to every pixel of `region` (8-bit, non-zero = inside).
  // When `source` is outside, the nearest region pixel is the source.
  GeodesicField(const cv::Mat& region, Pixel source);

  // Pixels, infinite when unreachable or outside the region.
  float DistanceAt(Pixel p) const;
  // The farthest reachable pixel of `candidates` (8-bit, image size); false when
  // none is reachable.
  bool Farthest(const cv::Mat& candidates, Pixel* out) const;
  // The path from `target` back to the source (target first); empty when unreachable.
  std::vector<Pixel> PathFrom(Pixel target) const;

 private:
  cv::Rect box_;      // the region's bounding box; the fields below are box-sized
  cv::Mat distance_;  // CV_32F
  cv::Mat parent_;    // CV_32S, index into the box (v * width + u), -1 at the source
};

}  // namespace depthcap::skeleton_internal
