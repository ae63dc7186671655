// Fixed point: the one home of depthcap's integer arithmetic for the contour and the
// Fourier descriptor. Everything here is exact integer arithmetic, so its results are
// bit-identical on every machine (x86-64, arm64). docs/fixed-point.md has the whole
// story: formats, rounding, saturation, overflow bounds, measured error.
//
// Q formats (Qn = a signed integer holding value * 2^n; UQn = unsigned):
//   contour point coordinates   Q8 pixels,  int32   (kPointFractionBits)
//   arc length                  Q16 pixels, int64   (kArcFractionBits)
//   twiddles cos/sin            Q30,        int32   (kTwiddleFractionBits, trig.h)
//   DFT accumulators            Q38 pixels, int64   (Q8 * Q30)
//   Fourier coefficients Z(k)   Q16 pixels, int64   (kCoefficientFractionBits)
//   descriptor values FD(k)     UQ1.15,     uint16  (kDescriptorFractionBits)
//
// Rounding rule (the only one): round to nearest, ties toward +infinity, i.e.
// floor(x + 1/2). RoundingShiftRight and RoundingDivide implement it.
// Saturation rule: only the descriptor saturates (SaturateToUint16, to 0..65535);
// every other quantity has a proven bound (docs/fixed-point.md) enforced by the input
// range checks of the functions that produce it.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>

namespace depthcap::fixed {

inline constexpr int kPointFractionBits = 8;
inline constexpr int kArcFractionBits = 16;
inline constexpr int kTwiddleFractionBits = 30;
inline constexpr int kCoefficientFractionBits = 16;
inline constexpr int kDescriptorFractionBits = 15;

// A contour point, Q8 pixels (image u right, v down): value = pixels * 256.
struct FixedPoint2 {
  int32_t x = 0;  // Q8 pixels
  int32_t y = 0;  // Q8 pixels
  friend bool operator==(const FixedPoint2&, const FixedPoint2&) = default;
};

// Whole pixels to Q8.
constexpr int32_t PixelsToQ8(int32_t pixels) { return pixels * (1 << kPointFractionBits); }

// floor(value / 2^shift + 1/2): round to nearest, ties toward +infinity.
// REQUIRES: 0 < shift < 63 and value + 2^(shift-1) does not overflow.
constexpr int64_t RoundingShiftRight(int64_t value, int shift) {
  return (value + (int64_t{1} << (shift - 1))) >> shift;  // arithmetic shift (C++20)
}

// floor(numerator / denominator + 1/2): round to nearest, ties toward +infinity.
// REQUIRES: denominator > 0; 2 * |numerator| + denominator does not overflow.
constexpr int64_t RoundingDivide(int64_t numerator, int64_t denominator) {
  const int64_t twice = 2 * numerator + denominator;
  const int64_t d2 = 2 * denominator;
  const int64_t q = twice / d2;                       // truncates toward zero
  return (twice % d2 != 0 && twice < 0) ? q - 1 : q;  // make it a floor
}

// The largest r with r*r <= n (exact for every uint64).
uint64_t IntegerSqrt(uint64_t n);

// value clamped to 0..65535.
constexpr uint16_t SaturateToUint16(int64_t value) {
  if (value < 0) return 0;
  if (value > 0xFFFF) return 0xFFFF;
  return static_cast<uint16_t>(value);
}

}  // namespace depthcap::fixed
