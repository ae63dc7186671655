// The person's outer boundary and its arc-length resampling, in integer arithmetic.
//
// Boundary: OpenCV findContours (RETR_EXTERNAL, CHAIN_APPROX_NONE) on the mask; of the
// outer contours the one with the largest enclosed area wins (ties: the first found).
// It is an 8-connected chain of boundary pixels (whole pixels, image u right, v down).
//
// Normalised start and orientation (used by every contour this module returns):
//   start:       the topmost boundary pixel, leftmost among those (min v, then min u);
//   orientation: clockwise as seen on the screen (v down), which is positive signed
//                area sum(x_i*y_(i+1) - x_(i+1)*y_i) in (u, v); a person's outline
//                then has its main energy in Fourier coefficient Z(+1).
//
// Resampling: M points equally spaced in arc length along the closed polygon, the
// first one on the start pixel. Arc length is summed in Q16 pixels from IntegerSqrt
// of each step's squared length; points are interpolated on the polygon's segments
// and rounded to Q8 (lib/fixed/fixed.h rounding rule). Bit-identical on every machine.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/fixed/fixed.h"

namespace depthcap {

using fixed::FixedPoint2;

// A boundary pixel, whole pixels.
struct PixelPoint {
  int32_t u = 0;
  int32_t v = 0;
  friend bool operator==(const PixelPoint&, const PixelPoint&) = default;
};

// The raw boundary polygon (closed: the last point connects back to the first),
// normalised start and orientation as above. For drawing and for resampling.
struct BoundaryPolygon {
  std::vector<PixelPoint> pixels;
  int64_t twice_area = 0;  // 2 * enclosed area, pixels^2 (> 0 after normalisation)
};

// M contour points, Q8 pixels, equally spaced in arc length, start and orientation
// normalised as above.
struct Contour {
  std::vector<FixedPoint2> points;  // Q8 pixels
  int64_t perimeter_q16 = 0;        // the polygon's arc length, Q16 pixels
};

inline constexpr int kDefaultSampleCount = 128;
inline constexpr int kMaxSampleCount = 4096;

// The largest outer boundary of `mask` (pixels with value != 0 are set).
// NotFound: no set pixel, or the largest boundary encloses no area (a single pixel,
// a one-pixel-wide line). InvalidArgument: data.size() != width*height, or a size
// outside 1..4095 pixels.
Result<BoundaryPolygon> ExtractBoundary(const Mask& mask);

// Rotates and reverses `pixels` (a closed polygon) into the normalised start and
// orientation. Returns twice the signed area after normalisation (>= 0).
int64_t NormaliseStartAndOrientation(std::vector<PixelPoint>* pixels);

// `sample_count` points equally spaced in arc length along the closed polygon.
// InvalidArgument: sample_count outside 3..kMaxSampleCount, fewer than 2 distinct
// points, or a coordinate outside -4095..4095, or a perimeter of 2^24 pixels or more. The polygon is used as given (no
// normalisation): the first sample is pixels[0].
Result<Contour> ResampleByArcLength(const std::vector<PixelPoint>& pixels, int sample_count);

// ExtractBoundary + ResampleByArcLength.
Result<Contour> ExtractContour(const Mask& mask, int sample_count = kDefaultSampleCount);

}  // namespace depthcap
