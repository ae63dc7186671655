// Small helpers shared by the descriptor tests.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "lib/descriptor/descriptor.h"

namespace depthcap::testing {

inline constexpr double kDescriptorLsb = 1.0 / 32768.0;  // one UQ1.15 step

inline Descriptor Describe(const Mask& m, const DescriptorParams& p) {
  Result<Descriptor> d = DescribeMask(m, p);
  REQUIRE(d.ok());
  return *d;
}

// max_i |a_i - b_i| in FD units.
inline double MaxDifference(const Descriptor& a, const Descriptor& b) {
  REQUIRE(a.values.size() == b.values.size());
  double worst = 0;
  for (size_t i = 0; i < a.values.size(); ++i) {
    const double d = static_cast<double>(a.values[i]) - static_cast<double>(b.values[i]);
    worst = std::max(worst, std::fabs(d) * kDescriptorLsb);
  }
  return worst;
}

}  // namespace depthcap::testing
