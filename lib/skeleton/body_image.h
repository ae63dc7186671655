// Internal to lib/skeleton: the body mask as an OpenCV image and small pixel helpers.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "lib/core/mask.h"

namespace depthcap::skeleton_internal {

struct Pixel {
  int u = 0;  // column, pixels
  int v = 0;  // row, pixels
};

// The mask as an 8-bit image, 255 where set.
cv::Mat ToImage(const Mask& mask);

// 8-connected components of `binary` (8-bit, non-zero = set). Our own labelling:
// OpenCV 4.6's connectedComponents never returns under qemu-aarch64 (the arm64 test
// runs), and this one is simple enough to trust.
struct Components {
  cv::Mat labels;             // CV_32S, 0 = background, 1..count
  std::vector<int> area;      // pixels, indexed by label (area[0] unused)
  std::vector<cv::Rect> box;  // bounding boxes, indexed by label
  int count() const { return static_cast<int>(area.size()) - 1; }
};
Components LabelComponents(const cv::Mat& binary);

// The largest 8-connected component of `binary` (8-bit, non-zero = set), 255 where
// set; all zero when `binary` is empty.
cv::Mat LargestComponent(const cv::Mat& binary);

// The 8-connected component of `binary` that contains `seed`; all zero when `seed`
// is not set.
cv::Mat ComponentAt(const cv::Mat& binary, Pixel seed);

// Number of non-zero pixels in row v of `binary`, and its leftmost and rightmost
// set columns (-1 when the row is empty).
struct RowSpan {
  int left = -1;
  int right = -1;
  int width() const { return left < 0 ? 0 : right - left + 1; }
};
RowSpan SpanOfRow(const cv::Mat& binary, int v);

}  // namespace depthcap::skeleton_internal
