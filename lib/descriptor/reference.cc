#include "lib/descriptor/reference.h"

#include <cmath>
#include <numbers>

namespace depthcap::reference {

std::vector<std::complex<double>> FourierCoefficients(const std::vector<fixed::FixedPoint2>& points,
                                                      const std::vector<int>& frequencies) {
  const double m_count = static_cast<double>(points.size());
  const double scale = 1.0 / (1 << fixed::kPointFractionBits);
  std::vector<std::complex<double>> out;
  for (int k : frequencies) {
    std::complex<double> sum = 0;
    for (size_t m = 0; m < points.size(); ++m) {
      const double angle = -2.0 * std::numbers::pi * static_cast<double>(m) * k / m_count;
      const std::complex<double> z(points[m].x * scale, points[m].y * scale);
      sum += z * std::complex<double>(std::cos(angle), std::sin(angle));
    }
    out.push_back(sum / m_count);
  }
  return out;
}

std::vector<double> FourierDescriptor(const std::vector<fixed::FixedPoint2>& points, const DescriptorParams& params) {
  const std::vector<int> frequencies = DescriptorFrequencies(params);
  const std::vector<std::complex<double>> z = FourierCoefficients(points, frequencies);
  const double first = std::abs(FourierCoefficients(points, {1})[0]);
  std::vector<double> out;
  for (const std::complex<double>& c : z) out.push_back(std::abs(c) / first);
  return out;
}

}  // namespace depthcap::reference
