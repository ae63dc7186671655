// Double-precision reference of the Fourier descriptor, for tests only: the pipeline
// never links it (target depthcap_descriptor_reference). Same definitions as
// fourier.h / descriptor.h, computed with std::cos/std::sin in double and not rounded.
#pragma once

#include <complex>
#include <vector>

#include "lib/descriptor/descriptor.h"

namespace depthcap::reference {

// Z(k), pixels, of points given in Q8 pixels.
std::vector<std::complex<double>> FourierCoefficients(const std::vector<fixed::FixedPoint2>& points,
                                                      const std::vector<int>& frequencies);

// FD(k) = |Z(k)| / |Z(1)| as doubles, in DescriptorFrequencies(params) order.
// REQUIRES: valid params and points.size() == params.sample_count.
std::vector<double> FourierDescriptor(const std::vector<fixed::FixedPoint2>& points, const DescriptorParams& params);

}  // namespace depthcap::reference
