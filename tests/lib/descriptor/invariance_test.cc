// Invariance of the descriptor (the point of eqs. 2-4): translation (exact), start
// point, rotation and scale. Tolerances are the measured errors (printed, and quoted
// in docs/fixed-point.md) with a margin; rotation and scale are dominated by the
// re-rasterisation of the shape, not by fixed point.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "tests/lib/descriptor/helpers.h"
#include "tests/support/test_shapes.h"

using namespace depthcap;
using depthcap::testing::Describe;
using depthcap::testing::MaxDifference;

namespace {

const DescriptorParams kAllParams[] = {{128, 16, false}, {128, 16, true}, {64, 8, false}};

Mask RotateQuarterTurn(const Mask& m) {  // 90 degrees, exact: (u, v) -> (h-1-v, u)
  Mask out(m.height, m.width);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) out.at(m.height - 1 - v, u) = m.at(u, v);
  return out;
}

// The largest MaxDifference between a variant's descriptor and the reference's, over
// every variant and every one of kAllParams.
double WorstDifference(const Mask& reference, const std::vector<Mask>& variants) {
  double worst = 0;
  for (const DescriptorParams& p : kAllParams) {
    const Descriptor described = Describe(reference, p);
    for (const Mask& v : variants) worst = std::max(worst, MaxDifference(Describe(v, p), described));
  }
  return worst;
}

}  // namespace

TEST_CASE("Translation by whole pixels leaves the descriptor bit-identical", "[descriptor][invariance]") {
  const Mask here = testing::IntegerPersonMask(200, 160, 1, 3, 2);
  for (const DescriptorParams& p : kAllParams) {
    const Descriptor reference = Describe(here, p);
    for (int shift : {1, 17, 40}) {
      // the Q30 table is exactly antisymmetric, so sum_m w^(mk) = 0 exactly for k != 0
      CHECK(Describe(testing::IntegerPersonMask(200, 160, 1, 3 + shift, 2 + shift / 2), p) == reference);
    }
  }
}

TEST_CASE("The start point does not matter (cyclic shifts of the points)", "[descriptor][invariance]") {
  Result<Contour> c = ExtractContour(testing::IntegerPersonMask(200, 160, 1, 3, 2), 128);
  REQUIRE(c.ok());
  double worst = 0;
  for (const DescriptorParams& p : {DescriptorParams{128, 16, false}, DescriptorParams{128, 16, true}}) {
    const Result<Descriptor> reference = FourierDescriptor(c->points, p);
    REQUIRE(reference.ok());
    for (int s = 1; s < 128; s += 7) {
      std::vector<fixed::FixedPoint2> shifted = c->points;
      std::rotate(shifted.begin(), shifted.begin() + s, shifted.end());
      Result<Descriptor> d = FourierDescriptor(shifted, p);
      REQUIRE(d.ok());
      worst = std::max(worst, MaxDifference(*d, *reference));
    }
  }
  std::printf("start-point invariance: max |dFD| = %.3g (%.1f LSB)\n", worst, worst * 32768);
  CHECK(worst <= 2.0 / 32768);  // twiddle rounding differs per phase; measured 0 LSB
}

TEST_CASE("An exact quarter-turn rotation changes the descriptor by rounding only", "[descriptor][invariance]") {
  const Mask upright = testing::IntegerPersonMask(200, 160, 1, 3, 2);
  std::vector<Mask> turned = {RotateQuarterTurn(upright)};
  for (int q = 2; q <= 3; ++q) turned.push_back(RotateQuarterTurn(turned.back()));
  const double worst = WorstDifference(upright, turned);
  std::printf("quarter-turn invariance: max |dFD| = %.3g (%.1f LSB)\n", worst, worst * 32768);
  // same pixel chain from another start pixel: resampling phase shifts by < 1 sample
  CHECK(worst <= 0.01);
}

TEST_CASE("Rotation by any angle changes the descriptor by rasterisation only", "[descriptor][invariance]") {
  const auto shape = testing::IrregularPolygon();
  const Mask upright = testing::RasterisePolygon(240, 240, shape, 0, 2.5, 120, 120);
  std::vector<Mask> turned;
  for (int degrees = 10; degrees < 360; degrees += 25)
    turned.push_back(testing::RasterisePolygon(240, 240, shape, degrees, 2.5, 120, 120));
  const double worst = WorstDifference(upright, turned);
  std::printf("rotation invariance (radius ~100 px): max |dFD| = %.3g\n", worst);
  // Measured 0.0195, the same for every M and K: the 8-connected pixel chain's length
  // depends on each edge's angle (a staircase is longer than its line), so arc-length
  // sampling redistributes the points as the shape turns. A vertex moved by 14 px
  // (below) changes the descriptor by only 0.03: rotation costs real resolution.
  CHECK(worst <= 0.03);
  auto dented = shape;
  dented[4] = {30, 20};
  const Mask other = testing::RasterisePolygon(240, 240, dented, 0, 2.5, 120, 120);
  CHECK(MaxDifference(Describe(other, kAllParams[0]), Describe(upright, kAllParams[0])) > worst);
}

TEST_CASE("Scale changes the descriptor by rasterisation only", "[descriptor][invariance]") {
  const auto shape = testing::IrregularPolygon();
  const Mask big = testing::RasterisePolygon(360, 360, shape, 20, 4.0, 180, 180);
  std::vector<Mask> smaller;
  for (double scale : {1.5, 2.0, 3.0})
    smaller.push_back(testing::RasterisePolygon(360, 360, shape, 20, scale, 180, 180));
  const double worst = WorstDifference(big, smaller);
  std::printf("scale invariance (radius 60..160 px): max |dFD| = %.3g\n", worst);
  CHECK(worst <= 0.01);  // measured 0.0031
}
