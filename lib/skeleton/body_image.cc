#include "lib/skeleton/body_image.h"

#include <algorithm>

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

namespace {

// Labels the component holding `seed` with `label` by a flood fill; returns its
// bounding box and area.
void Flood(const cv::Mat& binary, Pixel seed, int label, cv::Mat* labels, std::vector<Pixel>* stack, cv::Rect* box,
           int* area) {
  int u0 = seed.u, u1 = seed.u, v0 = seed.v, v1 = seed.v;
  *area = 0;
  stack->clear();
  stack->push_back(seed);
  labels->at<int>(seed.v, seed.u) = label;
  while (!stack->empty()) {
    const Pixel p = stack->back();
    stack->pop_back();
    ++*area;
    u0 = std::min(u0, p.u), u1 = std::max(u1, p.u), v0 = std::min(v0, p.v), v1 = std::max(v1, p.v);
    for (int dv = -1; dv <= 1; ++dv) {
      for (int du = -1; du <= 1; ++du) {
        const int u = p.u + du, v = p.v + dv;
        if (u < 0 || v < 0 || u >= binary.cols || v >= binary.rows) continue;
        if (binary.at<uint8_t>(v, u) == 0 || labels->at<int>(v, u) != 0) continue;
        labels->at<int>(v, u) = label;
        stack->push_back(Pixel{u, v});
      }
    }
  }
  *box = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
}

}  // namespace

Components LabelComponents(const cv::Mat& binary) {
  Components c;
  c.labels = cv::Mat::zeros(binary.size(), CV_32S);
  c.area.push_back(0);
  c.box.push_back(cv::Rect());
  std::vector<Pixel> stack;
  for (int v = 0; v < binary.rows; ++v) {
    for (int u = 0; u < binary.cols; ++u) {
      if (binary.at<uint8_t>(v, u) == 0 || c.labels.at<int>(v, u) != 0) continue;
      cv::Rect box;
      int area = 0;
      Flood(binary, Pixel{u, v}, c.count() + 1, &c.labels, &stack, &box, &area);
      c.area.push_back(area);
      c.box.push_back(box);
    }
  }
  return c;
}

cv::Mat LargestComponent(const cv::Mat& binary) {
  const Components c = LabelComponents(binary);
  int best = 0;
  for (int i = 1; i <= c.count(); ++i) {
    if (best == 0 || c.area[static_cast<size_t>(i)] > c.area[static_cast<size_t>(best)]) best = i;
  }
  if (best == 0) return cv::Mat::zeros(binary.size(), CV_8U);
  cv::Mat out = c.labels == best;
  return out;
}

cv::Mat ComponentAt(const cv::Mat& binary, Pixel seed) {
  if (binary.at<uint8_t>(seed.v, seed.u) == 0) return cv::Mat::zeros(binary.size(), CV_8U);
  const Components c = LabelComponents(binary);
  cv::Mat out = c.labels == c.labels.at<int>(seed.v, seed.u);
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
