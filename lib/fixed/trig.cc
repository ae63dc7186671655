#include "lib/fixed/trig.h"

#include <array>
#include <cstddef>

#include "lib/fixed/sine_table.h"

namespace depthcap::fixed {
namespace {

static_assert(kSineTableStepsPerTurn == kStepsPerTurn);
constexpr int kQuarter = kStepsPerTurn / 4;

// sin of step s in [0, 4096) by quarter-wave symmetry.
constexpr int32_t SineOfReducedStep(int s) {
  if (s <= kQuarter) return kQuarterSineQ30[s];
  if (s <= 2 * kQuarter) return kQuarterSineQ30[2 * kQuarter - s];
  if (s <= 3 * kQuarter) return -kQuarterSineQ30[s - 2 * kQuarter];
  return -kQuarterSineQ30[kStepsPerTurn - s];
}

// The whole turn, built from the quarter table at compile time (a table lookup per
// call, no branches in the DFT's inner loop).
constexpr std::array<CosSinQ30, kStepsPerTurn> BuildFullTurn() {
  std::array<CosSinQ30, kStepsPerTurn> table{};
  for (int s = 0; s < kStepsPerTurn; ++s) {
    table[static_cast<std::size_t>(s)] = {SineOfReducedStep((s + kQuarter) % kStepsPerTurn),  // cos x = sin(x + pi/2)
                                          SineOfReducedStep(s)};
  }
  return table;
}

constexpr std::array<CosSinQ30, kStepsPerTurn> kFullTurn = BuildFullTurn();

}  // namespace

CosSinQ30 CosSinOfStep(int64_t step) {
  return kFullTurn[static_cast<std::size_t>(step & (kStepsPerTurn - 1))];  // two's complement mod 4096
}

}  // namespace depthcap::fixed
