// Machine-independent cosine and sine in Q30, from the generated table sine_table.h
// (tools/gen-fixed-tables; never std::sin, whose libm differs between machines).
//
// Angles are whole steps of a circle of kStepsPerTurn = 4096 steps:
// angle = 2*pi * step / 4096. Any step (negative too) is taken modulo 4096.
// Values are correctly rounded: |table - exact * 2^30| <= 1/2.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>

namespace depthcap::fixed {

inline constexpr int kStepsPerTurn = 4096;

struct CosSinQ30 {
  int32_t cos = 0;  // Q30, in [-2^30, 2^30]
  int32_t sin = 0;  // Q30, in [-2^30, 2^30]
};

// cos and sin of 2*pi*step/4096, Q30.
CosSinQ30 CosSinOfStep(int64_t step);

}  // namespace depthcap::fixed
