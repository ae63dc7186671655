#include "lib/skeleton/body_image.h"

#include <opencv2/imgproc.hpp>

namespace depthcap::skeleton_internal {

cv::Mat ToImage(const Mask& mask) {
  cv::Mat image(mask.height, mask.width, CV_8U);
  for (int v = 0; v < mask.height; ++v) {
    auto* row = image.ptr<uint8_t>(v);
    for (int u = 0; u < mask.width; ++u) row[u] = mask.at(u, v) ? 255 : 0;
  }
  return image;
}

cv::Mat LargestComponent(const cv::Mat& binary) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids, 8, CV_32S);
  int best = 0;
  int best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) {
      best_area = area;
      best = i;
    }
  }
  if (best == 0) return cv::Mat::zeros(binary.size(), CV_8U);
  cv::Mat out = labels == best;
  return out;
}

cv::Mat ComponentAt(const cv::Mat& binary, Pixel seed) {
  if (binary.at<uint8_t>(seed.v, seed.u) == 0) return cv::Mat::zeros(binary.size(), CV_8U);
  cv::Mat labels;
  cv::connectedComponents(binary, labels, 8, CV_32S);
  cv::Mat out = labels == labels.at<int>(seed.v, seed.u);
  return out;
}

RowSpan SpanOfRow(const cv::Mat& binary, int v) {
  RowSpan span;
  const auto* row = binary.ptr<uint8_t>(v);
  for (int u = 0; u < binary.cols; ++u) {
    if (row[u] == 0) continue;
    if (span.left < 0) span.left = u;
    span.right = u;
  }
  return span;
}

}  // namespace depthcap::skeleton_internal
