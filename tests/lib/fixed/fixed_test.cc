#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "lib/fixed/fixed.h"
#include "lib/fixed/trig.h"

using namespace depthcap::fixed;

namespace {

bool IsFloorSqrt(uint64_t n, uint64_t r) {
  constexpr uint64_t kMaxRoot = 0xFFFFFFFFu;  // (kMaxRoot + 1)^2 = 2^64 > any n
  if (r > kMaxRoot || r * r > n) return false;
  return r == kMaxRoot || n < (r + 1) * (r + 1);
}

}  // namespace

TEST_CASE("IntegerSqrt is the exact floor of the square root", "[fixed]") {
  for (uint64_t n = 0; n < 70000; ++n) REQUIRE(IsFloorSqrt(n, IntegerSqrt(n)));
  for (uint64_t r : {uint64_t{1} << 20, uint64_t{3037000499}, uint64_t{4294967295}}) {
    CHECK(IntegerSqrt(r * r) == r);
    CHECK(IntegerSqrt(r * r - 1) == r - 1);
    CHECK(IntegerSqrt(r * r + 1) == r);
  }
  CHECK(IntegerSqrt(UINT64_MAX) == 4294967295u);
  std::mt19937_64 random(12345);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t n = random() >> (i % 64);
    REQUIRE(IsFloorSqrt(n, IntegerSqrt(n)));
  }
}

TEST_CASE("Rounding is to nearest with ties toward +infinity", "[fixed]") {
  CHECK(RoundingShiftRight(3, 1) == 2);    // 1.5 -> 2
  CHECK(RoundingShiftRight(-3, 1) == -1);  // -1.5 -> -1
  CHECK(RoundingShiftRight(-5, 2) == -1);  // -1.25 -> -1
  CHECK(RoundingShiftRight(-7, 2) == -2);  // -1.75 -> -2
  CHECK(RoundingDivide(3, 2) == 2);
  CHECK(RoundingDivide(-3, 2) == -1);
  CHECK(RoundingDivide(-7, 4) == -2);
  CHECK(RoundingDivide(7, 3) == 2);
  for (int64_t n = -300; n <= 300; ++n) {
    for (int64_t d = 1; d <= 17; ++d) {
      const int64_t expected = static_cast<int64_t>(std::floor(static_cast<double>(n) / static_cast<double>(d) + 0.5));
      REQUIRE(RoundingDivide(n, d) == expected);
    }
    for (int s = 1; s <= 6; ++s) REQUIRE(RoundingShiftRight(n, s) == RoundingDivide(n, int64_t{1} << s));
  }
}

TEST_CASE("SaturateToUint16 clamps to 0..65535", "[fixed]") {
  CHECK(SaturateToUint16(-1) == 0);
  CHECK(SaturateToUint16(65535) == 65535);
  CHECK(SaturateToUint16(65536) == 65535);
  CHECK(SaturateToUint16(1234) == 1234);
}

TEST_CASE("Table cos/sin are correctly rounded Q30 and symmetric", "[fixed]") {
  double worst = 0;
  for (int s = 0; s < kStepsPerTurn; ++s) {
    const CosSinQ30 t = CosSinOfStep(s);
    const double angle = 2.0 * M_PI * s / kStepsPerTurn;
    worst = std::max(worst, std::fabs(t.cos - std::cos(angle) * (1 << 30)));
    worst = std::max(worst, std::fabs(t.sin - std::sin(angle) * (1 << 30)));
    const CosSinQ30 opposite = CosSinOfStep(s + kStepsPerTurn / 2);
    REQUIRE(opposite.cos == -t.cos);  // exact: what makes translation invariance exact
    REQUIRE(opposite.sin == -t.sin);
    const CosSinQ30 negative = CosSinOfStep(-s);
    REQUIRE(negative.cos == t.cos);
    REQUIRE(negative.sin == -t.sin);
  }
  INFO("max |table - libm * 2^30| = " << worst);
  CHECK(worst <= 0.5 + 1e-3);  // libm's own error is far below 1e-3 LSB
  CHECK(CosSinOfStep(0).cos == (1 << 30));
  CHECK(CosSinOfStep(1024).sin == (1 << 30));
  CHECK(CosSinOfStep(4096 * 3 + 5).sin == CosSinOfStep(5).sin);
}
