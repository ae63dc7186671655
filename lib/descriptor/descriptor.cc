#include "lib/descriptor/descriptor.h"

#include <cassert>
#include <cstdlib>

namespace depthcap {

std::string DescriptorParamsId(const DescriptorParams& params) {
  return "fd" + std::to_string(kDescriptorFormatVersion) + "-m" + std::to_string(params.sample_count) + "-k" +
         std::to_string(params.coefficients) + (params.both_signs ? "-both" : "-pos");
}

Status ValidateDescriptorParams(const DescriptorParams& params) {
  const std::string id = DescriptorParamsId(params);
  if (!IsValidFourierSampleCount(params.sample_count)) {
    return Status::InvalidArgument("descriptor " + id + ": sample_count " + std::to_string(params.sample_count) +
                                   " is not a power of two in 8..256");
  }
  if (params.coefficients < 1) {
    return Status::InvalidArgument("descriptor " + id + ": coefficients must be at least 1");
  }
  if (params.both_signs && params.coefficients % 2 != 0) {
    return Status::InvalidArgument("descriptor " + id + ": both_signs needs an even coefficient count");
  }
  const int highest = params.both_signs ? params.coefficients / 2 + 1 : params.coefficients + 1;
  if (2 * highest >= params.sample_count) {
    return Status::InvalidArgument("descriptor " + id + ": frequency " + std::to_string(highest) +
                                   " is not below M/2 = " + std::to_string(params.sample_count / 2));
  }
  return Status::Ok();
}

std::vector<int> DescriptorFrequencies(const DescriptorParams& params) {
  std::vector<int> k;
  if (params.both_signs) {
    const int half = params.coefficients / 2;
    for (int f = -half; f <= -1; ++f) k.push_back(f);
    for (int f = 2; f <= half + 1; ++f) k.push_back(f);
  } else {
    for (int f = 2; f <= params.coefficients + 1; ++f) k.push_back(f);
  }
  return k;
}

Result<Descriptor> FourierDescriptor(const std::vector<fixed::FixedPoint2>& points, const DescriptorParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateDescriptorParams(params));
  if (points.size() != static_cast<size_t>(params.sample_count)) {
    return Status::InvalidArgument("descriptor " + DescriptorParamsId(params) + ": got " +
                                   std::to_string(points.size()) + " contour points");
  }
  std::vector<int> frequencies = DescriptorFrequencies(params);
  frequencies.push_back(1);  // the normaliser, last
  Result<std::vector<ComplexQ16>> z = FourierCoefficients(points, frequencies);
  if (!z.ok()) return z.status();
  const int64_t first = static_cast<int64_t>(MagnitudeQ16(z->back()));
  if (first == 0) return Status::InvalidArgument("contour has no first harmonic: |Z(1)| = 0");
  Descriptor out;
  out.values.reserve(frequencies.size() - 1);
  for (size_t i = 0; i + 1 < z->size(); ++i) {
    const int64_t magnitude = static_cast<int64_t>(MagnitudeQ16((*z)[i]));
    const int64_t ratio = fixed::RoundingDivide(magnitude << fixed::kDescriptorFractionBits, first);
    out.values.push_back(fixed::SaturateToUint16(ratio));
  }
  return out;
}

Result<Descriptor> DescribeMask(const Mask& mask, const DescriptorParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateDescriptorParams(params));
  Result<Contour> contour = ExtractContour(mask, params.sample_count);
  if (!contour.ok()) return contour.status();
  return FourierDescriptor(contour->points, params);
}

uint64_t SquaredDistance(const Descriptor& a, const Descriptor& b) {
  assert(a.values.size() == b.values.size());
  uint64_t sum = 0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    const int64_t d = int64_t{a.values[i]} - int64_t{b.values[i]};
    sum += static_cast<uint64_t>(d * d);
  }
  return sum;
}

}  // namespace depthcap
