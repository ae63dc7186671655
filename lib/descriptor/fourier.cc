#include "lib/descriptor/fourier.h"

#include <bit>
#include <string>

#include "lib/fixed/trig.h"

namespace depthcap {
namespace {

constexpr int32_t kCoordinateLimitQ8 = int32_t{1} << 20;

Status CheckPoints(const std::vector<fixed::FixedPoint2>& points) {
  if (points.size() > static_cast<size_t>(kMaxFourierSamples) ||
      !IsValidFourierSampleCount(static_cast<int>(points.size()))) {
    return Status::InvalidArgument("Fourier coefficients need a power of two in 8..256 contour points, got " +
                                   std::to_string(points.size()));
  }
  for (const fixed::FixedPoint2& p : points) {
    if (p.x <= -kCoordinateLimitQ8 || p.x >= kCoordinateLimitQ8 || p.y <= -kCoordinateLimitQ8 ||
        p.y >= kCoordinateLimitQ8) {
      return Status::InvalidArgument("contour point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                     ") Q8 is outside the +-4096 pixel range");
    }
  }
  return Status::Ok();
}

// Z(k) of points already checked; `shift` = log2(M) + Q38 - Q16.
ComplexQ16 OneCoefficient(const std::vector<fixed::FixedPoint2>& points, int k, int shift) {
  const int m_count = static_cast<int>(points.size());
  const int64_t step = int64_t{((k % m_count) + m_count) % m_count} * (fixed::kStepsPerTurn / m_count);
  int64_t angle = 0;
  int64_t re = 0;
  int64_t im = 0;
  for (const fixed::FixedPoint2& p : points) {
    const fixed::CosSinQ30 t = fixed::CosSinOfStep(angle);
    // z * exp(-j a) = (x + j y)(cos a - j sin a)
    re += int64_t{p.x} * t.cos + int64_t{p.y} * t.sin;
    im += int64_t{p.y} * t.cos - int64_t{p.x} * t.sin;
    angle += step;
  }
  return {fixed::RoundingShiftRight(re, shift), fixed::RoundingShiftRight(im, shift)};
}

}  // namespace

bool IsValidFourierSampleCount(int sample_count) {
  return sample_count >= kMinFourierSamples && sample_count <= kMaxFourierSamples &&
         std::has_single_bit(static_cast<unsigned>(sample_count));
}

Result<std::vector<ComplexQ16>> FourierCoefficients(const std::vector<fixed::FixedPoint2>& points,
                                                    const std::vector<int>& frequencies) {
  DEPTHCAP_RETURN_IF_ERROR(CheckPoints(points));
  const int log2_m = std::countr_zero(static_cast<unsigned>(points.size()));
  const int shift = log2_m + fixed::kPointFractionBits + fixed::kTwiddleFractionBits - fixed::kCoefficientFractionBits;
  std::vector<ComplexQ16> out;
  out.reserve(frequencies.size());
  for (int k : frequencies) out.push_back(OneCoefficient(points, k, shift));
  return out;
}

uint64_t MagnitudeQ16(const ComplexQ16& z) {
  const uint64_t re = static_cast<uint64_t>(z.re < 0 ? -z.re : z.re);
  const uint64_t im = static_cast<uint64_t>(z.im < 0 ? -z.im : z.im);
  return fixed::IntegerSqrt(re * re + im * im);
}

}  // namespace depthcap
