#include "lib/skeleton/torso.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace depthcap::skeleton_internal {
namespace {

// The opening (erode N times, dilate N times) with N from the body's thickness, and
// of what remains the piece holding the body's thickest point.
cv::Mat OpenToTorso(const cv::Mat& body, const SkeletonTuning& tuning) {
  // A zero border: the image's edge is outside the body (a body filling the image
  // must not look infinitely thick).
  cv::Mat padded, dist;
  cv::copyMakeBorder(body, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::distanceTransform(padded, dist, cv::DIST_L2, 3);
  double max_radius = 0;
  cv::Point thickest;
  cv::minMaxLoc(dist, nullptr, &max_radius, nullptr, &thickest);
  thickest -= cv::Point(1, 1);
  const int n = static_cast<int>(std::lround(tuning.torso_opening_share * max_radius));
  if (n < 1) return cv::Mat::zeros(body.size(), CV_8U);
  // Eroding by a disc of radius n keeps the pixels farther than n from the outside;
  // dilating back adds those within n of what is kept. Two distance transforms do
  // it in time independent of n (a large kernel would not). The 5x5 chamfer mask,
  // not DIST_MASK_PRECISE: OpenCV 4.6's precise transform never returns under
  // qemu-aarch64 (the arm64 test runs).
  const cv::Mat eroded = dist(cv::Rect(1, 1, body.cols, body.rows)) > n;
  cv::Mat to_eroded;
  cv::distanceTransform(~eroded, to_eroded, cv::DIST_L2, cv::DIST_MASK_5);
  const cv::Mat opened = (to_eroded <= n) & body;
  return ComponentAt(opened, Pixel{thickest.x, thickest.y});
}

bool RowRange(const cv::Mat& region, int* top, int* bottom) {
  *top = -1;
  for (int v = 0; v < region.rows; ++v) {
    if (cv::countNonZero(region.row(v)) == 0) continue;
    if (*top < 0) *top = v;
    *bottom = v;
  }
  return *top >= 0;
}

// The first row from `from` towards `to` (step +1 or -1) at least `min_width` wide.
int FirstWideRow(const cv::Mat& region, int from, int to, double min_width) {
  const int step = to >= from ? 1 : -1;
  for (int v = from; v != to + step; v += step) {
    if (SpanOfRow(region, v).width() >= min_width) return v;
  }
  return from;
}

Point2 Inset(const RowSpan& span, int row, double share, bool from_left) {
  const double inset = share * span.width();
  const double u = from_left ? span.left + inset : span.right - inset;
  return Point2{static_cast<float>(u), static_cast<float>(row)};
}

Point2 Midpoint(const Point2& a, const Point2& b) { return Point2{(a.u + b.u) / 2.0f, (a.v + b.v) / 2.0f}; }

// b: the top of the torso in the column between the shoulders.
Point2 NeckOnTop(const Torso& torso) {
  const int u = (torso.shoulder_span.left + torso.shoulder_span.right) / 2;
  int v = torso.top;
  while (v < torso.shoulder_row && torso.region.at<uint8_t>(v, u) == 0) ++v;
  return Point2{static_cast<float>(u), static_cast<float>(v)};
}

void PlaceJoints(const SkeletonTuning& tuning, Torso* t) {
  t->left_shoulder = Inset(t->shoulder_span, t->shoulder_row, tuning.shoulder_inset_share, true);
  t->right_shoulder = Inset(t->shoulder_span, t->shoulder_row, tuning.shoulder_inset_share, false);
  t->left_hip = Inset(t->hip_span, t->hip_row, tuning.hip_inset_share, true);
  t->right_hip = Inset(t->hip_span, t->hip_row, tuning.hip_inset_share, false);
  t->neck = NeckOnTop(*t);
  t->hip_centre = Midpoint(t->left_hip, t->right_hip);
  t->centre = Midpoint(t->neck, t->hip_centre);
}

}  // namespace

Result<Torso> FindTorso(const cv::Mat& body, const SkeletonTuning& tuning) {
  Torso t;
  t.region = OpenToTorso(body, tuning);
  if (!RowRange(t.region, &t.top, &t.bottom) || t.bottom - t.top < 2) {
    return Status::NotFound("skeleton: the body mask is too thin to hold a torso");
  }
  cv::dilate(t.region, t.grown, cv::Mat());
  t.grown &= body;
  t.mean_width = cv::countNonZero(t.region) / static_cast<double>(t.bottom - t.top + 1);
  t.shoulder_row = FirstWideRow(t.region, t.top, t.bottom, tuning.shoulder_width_share * t.mean_width);
  t.hip_row = FirstWideRow(t.region, t.bottom, t.top, tuning.hip_width_share * t.mean_width);
  if (t.hip_row <= t.shoulder_row) t.hip_row = t.bottom;
  const int max_drop = static_cast<int>(std::lround(tuning.hip_drop_widths * t.mean_width));
  t.hip_row = std::min(t.hip_row, t.shoulder_row + std::max(1, max_drop));
  t.shoulder_span = SpanOfRow(t.region, t.shoulder_row);
  t.hip_span = SpanOfRow(t.region, t.hip_row);
  PlaceJoints(tuning, &t);
  return t;
}

HeadEstimate FindHead(const cv::Mat& body, const Torso& torso) {
  const int half_band = std::max(1, static_cast<int>(torso.mean_width / 4));
  const int centre_u = static_cast<int>(torso.neck.u);
  const int u0 = std::max(0, centre_u - half_band);
  const int u1 = std::min(body.cols - 1, centre_u + half_band);
  const int bottom = static_cast<int>(torso.neck.v);
  double sum_u = 0;
  int count = 0;
  int topmost = -1;
  for (int v = 0; v < bottom; ++v) {
    const auto* row = body.ptr<uint8_t>(v);
    for (int u = u0; u <= u1; ++u) {
      if (row[u] == 0) continue;
      if (topmost < 0) topmost = v;
      sum_u += u;
      ++count;
    }
  }
  if (count == 0) {
    const float up = static_cast<float>(torso.mean_width * 0.5);
    return HeadEstimate{Point2{torso.neck.u, std::max(0.0f, torso.neck.v - up)}, 0.3f};
  }
  const float v = (static_cast<float>(topmost) + torso.neck.v) / 2.0f;
  return HeadEstimate{Point2{static_cast<float>(sum_u / count), v}, 1.0f};
}

}  // namespace depthcap::skeleton_internal
