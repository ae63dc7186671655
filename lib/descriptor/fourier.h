// Fourier coefficients of a closed contour in fixed point (paper eq. 3):
//   Z(k) = (1/M) sum_{m=0}^{M-1} z(m) exp(-j 2 pi m k / M),  z(m) = x(m) + j y(m).
// A direct DFT for the few frequencies asked for: M multiply-adds per frequency with
// cos/sin from lib/fixed/trig.h (Q30). Inputs Q8 pixels, accumulators Q38 int64,
// results Q16 pixels rounded by the lib/fixed rule. Bit-identical on every machine.
// Overflow bound (docs/fixed-point.md): |coordinate| < 2^20 (Q8), M <= 256 keeps every
// accumulator below 2^60.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <vector>

#include "lib/core/status.h"
#include "lib/fixed/fixed.h"

namespace depthcap {

// A complex number, Q16 pixels.
struct ComplexQ16 {
  int64_t re = 0;  // Q16 pixels
  int64_t im = 0;  // Q16 pixels
  friend bool operator==(const ComplexQ16&, const ComplexQ16&) = default;
};

inline constexpr int kMinFourierSamples = 8;
inline constexpr int kMaxFourierSamples = 256;

// True when M is a power of two in 8..256 (so 4096/M twiddle steps are whole).
bool IsValidFourierSampleCount(int sample_count);

// Z(k) for each k in `frequencies` (any integer, negative too; taken modulo M).
// InvalidArgument: points.size() not a power of two in 8..256, or a coordinate with
// |value| >= 2^20 (Q8, i.e. 4096 pixels).
Result<std::vector<ComplexQ16>> FourierCoefficients(const std::vector<fixed::FixedPoint2>& points,
                                                    const std::vector<int>& frequencies);

// floor(|z|), Q16 pixels.
uint64_t MagnitudeQ16(const ComplexQ16& z);

}  // namespace depthcap
