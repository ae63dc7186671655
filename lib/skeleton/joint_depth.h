// Internal to lib/skeleton: depth at a joint's pixel (step 5 of
// morphological_skeleton.h).
#pragma once

#include <opencv2/core.hpp>

#include "lib/core/depth_frame.h"

namespace depthcap::skeleton_internal {

// The median depth (mm) of the body's pixels with a reading within `radius` pixels
// of `p`; the window grows (up to 8 times) until it holds some, so a point on or
// beyond the silhouette's edge takes the depth of the body next to it. 0 when there
// is none.
float RobustDepthAt(const DepthFrame& frame, const cv::Mat& body, Point2 p, int radius);

// The median depth (mm) of the pixels of `region` (8-bit, non-zero = inside) with a
// reading; 0 when there is none.
float MedianDepthOf(const DepthFrame& frame, const cv::Mat& region);

}  // namespace depthcap::skeleton_internal
