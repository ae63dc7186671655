#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/reference.h"
#include "lib/fixed/trig.h"

using namespace depthcap;

namespace {

const DescriptorParams kPaper{128, 16, false};
const DescriptorParams kBothSigns{128, 16, true};

}  // namespace

TEST_CASE("DescriptorParams are validated and name their frequencies", "[descriptor]") {
  CHECK(ValidateDescriptorParams(kPaper).ok());
  CHECK(ValidateDescriptorParams(kBothSigns).ok());
  CHECK_FALSE(ValidateDescriptorParams({100, 16, false}).ok());  // not a power of two
  CHECK_FALSE(ValidateDescriptorParams({512, 16, false}).ok());
  CHECK_FALSE(ValidateDescriptorParams({128, 0, false}).ok());
  CHECK_FALSE(ValidateDescriptorParams({128, 15, true}).ok());  // odd K with both signs
  CHECK_FALSE(ValidateDescriptorParams({32, 15, false}).ok());  // k = 16 aliases at M = 32
  CHECK(ValidateDescriptorParams({32, 14, false}).ok());
  CHECK(DescriptorFrequencies({128, 4, false}) == std::vector<int>{2, 3, 4, 5});
  CHECK(DescriptorFrequencies({128, 4, true}) == std::vector<int>{-2, -1, 2, 3});
  CHECK(DescriptorParamsId(kPaper) == "fd1-m128-k16-pos");
  CHECK(DescriptorParamsId(kBothSigns) == "fd1-m128-k16-both");
}

TEST_CASE("FourierCoefficients refuses bad point counts and coordinates", "[descriptor]") {
  std::vector<fixed::FixedPoint2> points(100);
  CHECK(FourierCoefficients(points, {1}).status().code() == StatusCode::kInvalidArgument);
  points.resize(64);
  points[3].x = 1 << 20;
  CHECK(FourierCoefficients(points, {1}).status().code() == StatusCode::kInvalidArgument);
  std::vector<fixed::FixedPoint2> same(64, {100, 100});
  CHECK(FourierDescriptor(same, {64, 4, false}).status().code() == StatusCode::kInvalidArgument);
}

TEST_CASE("SquaredDistance is the exact integer sum of squares", "[descriptor]") {
  const Descriptor a{{0, 65535, 100}};
  const Descriptor b{{65535, 0, 103}};
  CHECK(SquaredDistance(a, b) == 2ull * 65535 * 65535 + 9);
  CHECK(SquaredDistance(a, a) == 0);
}

TEST_CASE("A sampled circle has Z(1) = radius and nothing else", "[descriptor]") {
  std::vector<fixed::FixedPoint2> circle;
  for (int m = 0; m < 128; ++m) {
    const fixed::CosSinQ30 t = fixed::CosSinOfStep(m * 32);  // exp(+j 2 pi m / 128)
    circle.push_back({static_cast<int32_t>(fixed::RoundingShiftRight(int64_t{t.cos} * 25 * 256, 30)) + 200 * 256,
                      static_cast<int32_t>(fixed::RoundingShiftRight(int64_t{t.sin} * 25 * 256, 30)) + 150 * 256});
  }
  Result<std::vector<ComplexQ16>> z = FourierCoefficients(circle, {0, 1, -1, 2});
  REQUIRE(z.ok());
  CHECK(std::abs((*z)[0].re - 200 * 65536) <= 1);  // Z(0) = centre
  CHECK(std::abs((*z)[0].im - 150 * 65536) <= 1);
  CHECK(std::abs(static_cast<int64_t>(MagnitudeQ16((*z)[1])) - 25 * 65536) <= 256);  // 25 px radius
  CHECK(MagnitudeQ16((*z)[2]) <= 256);  // under 1/256 px: the Q8 rounding of the points
  CHECK(MagnitudeQ16((*z)[3]) <= 256);
}
