// The normalised Fourier descriptor of a person's contour (paper eqs. 2-4), in fixed
// point: FD(k) = |Z(k)| / |Z(1)|, each value UQ1.15 in a uint16 (value = FD * 2^15,
// rounded by the lib/fixed rule, saturated at 65535 ~ 1.99997). FD(1) = 1 is constant
// and not stored. Invariant to translation, scale, rotation and start point up to the
// rounding and rasterisation errors measured in docs/fixed-point.md.
//
// Frequencies (in this order, DescriptorFrequencies()):
//   both_signs = false: k = 2, 3, ..., K+1                      (the paper's)
//   both_signs = true:  k = -K/2, ..., -1, 2, ..., K/2+1        (K even)
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/contour/contour.h"
#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/descriptor/fourier.h"

namespace depthcap {

// Bumped whenever any change (formats, rounding, contour normalisation, table) could
// change a stored descriptor's bits: a database with another version must be rebuilt.
inline constexpr int kDescriptorFormatVersion = 1;

// What a database stores beside its descriptors, so that one built with other
// parameters is refused rather than matched.
struct DescriptorParams {
  int sample_count = kDefaultSampleCount;  // M, contour points: a power of two in 8..256
  int coefficients = 16;                   // K, values stored per descriptor
  bool both_signs = false;                 // see the frequency list above
  friend bool operator==(const DescriptorParams&, const DescriptorParams&) = default;
};

// "fd1-m128-k16-pos" or "...-both": format version and parameters, for a database
// header and messages.
std::string DescriptorParamsId(const DescriptorParams& params);

// InvalidArgument naming the bad field: M not a power of two in 8..256; K < 1;
// both_signs with an odd K; a frequency with |k| >= M/2 (it would alias).
Status ValidateDescriptorParams(const DescriptorParams& params);

// The K frequencies k whose FD(k) a descriptor holds, in storage order.
// REQUIRES: ValidateDescriptorParams(params).ok().
std::vector<int> DescriptorFrequencies(const DescriptorParams& params);

struct Descriptor {
  std::vector<uint16_t> values;  // FD(k), UQ1.15, in DescriptorFrequencies() order
  friend bool operator==(const Descriptor&, const Descriptor&) = default;
};

// The descriptor of M contour points (Q8 pixels); points.size() must equal
// params.sample_count. InvalidArgument: bad params or points (see fourier.h), or
// |Z(1)| = 0 (a degenerate contour with no first harmonic).
Result<Descriptor> FourierDescriptor(const std::vector<fixed::FixedPoint2>& points, const DescriptorParams& params);

// ExtractContour(mask, params.sample_count) + FourierDescriptor. NotFound when the
// mask holds no usable outline (contour.h).
Result<Descriptor> DescribeMask(const Mask& mask, const DescriptorParams& params);

// sum (a_i - b_i)^2 in (UQ1.15)^2 units = Q30 (exact; < 2^32 * K).
// REQUIRES: a.values.size() == b.values.size().
uint64_t SquaredDistance(const Descriptor& a, const Descriptor& b);

}  // namespace depthcap
