#include "lib/contour/contour.h"

#include <algorithm>
#include <cstdlib>
#include <string>

#include <opencv2/imgproc.hpp>

namespace depthcap {
namespace {

constexpr int kMaxImageSide = 4095;
constexpr int32_t kMaxCoordinate = 4095;
constexpr int64_t kMaxPerimeterQ16 = int64_t{1} << 40;  // 2^24 pixels

int64_t TwiceSignedArea(const std::vector<PixelPoint>& p) {
  int64_t sum = 0;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    const PixelPoint& a = p[i];
    const PixelPoint& b = p[(i + 1) % n];
    sum += int64_t{a.u} * b.v - int64_t{b.u} * a.v;
  }
  return sum;
}

bool IsAboveOrLeftOf(const PixelPoint& a, const PixelPoint& b) { return a.v < b.v || (a.v == b.v && a.u < b.u); }

std::vector<PixelPoint> ToPixelPoints(const std::vector<cv::Point>& chain) {
  std::vector<PixelPoint> out;
  out.reserve(chain.size());
  for (const cv::Point& p : chain) out.push_back({p.x, p.y});
  return out;
}

// Length of the step from a to b, Q16 pixels (floor of the exact length).
int64_t StepLengthQ16(const PixelPoint& a, const PixelPoint& b) {
  const int64_t du = int64_t{b.u} - a.u;
  const int64_t dv = int64_t{b.v} - a.v;
  const uint64_t squared = static_cast<uint64_t>(du * du + dv * dv);
  return static_cast<int64_t>(fixed::IntegerSqrt(squared << (2 * fixed::kArcFractionBits)));
}

// The point at `offset_q16` along the segment a -> b of length `length_q16`, Q8.
FixedPoint2 Interpolate(const PixelPoint& a, const PixelPoint& b, int64_t offset_q16, int64_t length_q16) {
  const auto along = [&](int32_t from, int32_t to) {
    const int64_t delta_q8 = (int64_t{to} - from) * (1 << fixed::kPointFractionBits);
    const int64_t start_q8 = int64_t{from} * (1 << fixed::kPointFractionBits);
    return static_cast<int32_t>(start_q8 + fixed::RoundingDivide(delta_q8 * offset_q16, length_q16));
  };
  return {along(a.u, b.u), along(a.v, b.v)};
}

Status CheckPolygon(const std::vector<PixelPoint>& pixels, int sample_count) {
  if (sample_count < 3 || sample_count > kMaxSampleCount) {
    return Status::InvalidArgument("contour sample count " + std::to_string(sample_count) + " is outside 3.." +
                                   std::to_string(kMaxSampleCount));
  }
  for (const PixelPoint& p : pixels) {
    if (std::abs(p.u) > kMaxCoordinate || std::abs(p.v) > kMaxCoordinate) {
      return Status::InvalidArgument("contour point (" + std::to_string(p.u) + ", " + std::to_string(p.v) +
                                     ") is outside -4095..4095 pixels");
    }
  }
  return Status::Ok();
}

}  // namespace

int64_t NormaliseStartAndOrientation(std::vector<PixelPoint>* pixels) {
  std::vector<PixelPoint>& p = *pixels;
  if (p.empty()) return 0;
  // The first occurrence of the topmost-leftmost pixel becomes the start.
  size_t start = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    if (IsAboveOrLeftOf(p[i], p[start])) start = i;
  }
  std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(start), p.end());
  int64_t twice_area = TwiceSignedArea(p);
  if (twice_area < 0) {
    std::reverse(p.begin() + 1, p.end());  // keep the start, walk the other way
    twice_area = -twice_area;
  }
  return twice_area;
}

Result<BoundaryPolygon> ExtractBoundary(const Mask& mask) {
  if (mask.width < 1 || mask.height < 1 || mask.width > kMaxImageSide || mask.height > kMaxImageSide) {
    return Status::InvalidArgument("mask size " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                                   " is outside 1..4095 pixels");
  }
  if (mask.data.size() != static_cast<size_t>(mask.width) * static_cast<size_t>(mask.height)) {
    return Status::InvalidArgument("mask holds " + std::to_string(mask.data.size()) + " bytes, not width*height");
  }
  const cv::Mat image(mask.height, mask.width, CV_8UC1, const_cast<uint8_t*>(mask.data.data()));
  std::vector<std::vector<cv::Point>> chains;
  cv::findContours(image, chains, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  BoundaryPolygon best;
  for (const std::vector<cv::Point>& chain : chains) {
    std::vector<PixelPoint> pixels = ToPixelPoints(chain);
    const int64_t area = std::abs(TwiceSignedArea(pixels));
    if (area > best.twice_area) best = {std::move(pixels), area};
  }
  if (best.twice_area == 0) {
    return Status::NotFound(chains.empty() ? "mask has no set pixel" : "mask's largest outline encloses no area");
  }
  best.twice_area = NormaliseStartAndOrientation(&best.pixels);
  return best;
}

Result<Contour> ResampleByArcLength(const std::vector<PixelPoint>& pixels, int sample_count) {
  DEPTHCAP_RETURN_IF_ERROR(CheckPolygon(pixels, sample_count));
  const size_t n = pixels.size();
  std::vector<int64_t> lengths(n);
  int64_t perimeter = 0;
  for (size_t i = 0; i < n; ++i) {
    lengths[i] = StepLengthQ16(pixels[i], pixels[(i + 1) % n]);
    perimeter += lengths[i];
    if (perimeter >= kMaxPerimeterQ16) {
      return Status::InvalidArgument("contour perimeter exceeds 2^24 pixels");
    }
  }
  if (perimeter == 0) {
    return Status::InvalidArgument("contour has fewer than 2 distinct points");
  }
  Contour out;
  out.perimeter_q16 = perimeter;
  out.points.reserve(static_cast<size_t>(sample_count));
  size_t segment = 0;
  int64_t segment_start = 0;  // arc length at pixels[segment], Q16
  for (int i = 0; i < sample_count; ++i) {
    const int64_t target = int64_t{i} * perimeter / sample_count;  // floor, < perimeter
    while (segment_start + lengths[segment] <= target) segment_start += lengths[segment++];
    out.points.push_back(
        Interpolate(pixels[segment], pixels[(segment + 1) % n], target - segment_start, lengths[segment]));
  }
  return out;
}

Result<Contour> ExtractContour(const Mask& mask, int sample_count) {
  Result<BoundaryPolygon> boundary = ExtractBoundary(mask);
  if (!boundary.ok()) return boundary.status();
  return ResampleByArcLength(boundary->pixels, sample_count);
}

}  // namespace depthcap
