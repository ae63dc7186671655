// The fixed, deterministic OSC test sequence that osc_fixture_sender sends and the
// receiver tests (tests/lib/osc/receivers_test.py) expect; both compute it from these
// formulas, so keep them in step.
//
// Frame k of n (k = 0..n-1), one user, id 1:
//   frame_number = 1000 + k, capture_time_us = 5000000 + 33333 k
//   joint j (0..14, skeleton order): X = 100 j - 700 + k, Y = 1000 - 50 j, Z = 2500 + 10 k (mm)
//   confidence 0.25 where (j + k) % 5 == 0, else 1 (OSCeleton leaves the 0.25 ones out)
//   matched from k = 3 on: motion "fixture_motion_<k % 3>", action "high arm wave",
//   progress k / (n - 1), cost 0.5, confidence 0.75
#pragma once

#include "lib/osc/messages.h"

namespace depthcap::osc::testing {

FrameMessage FixtureFrame(int k, int n);

}  // namespace depthcap::osc::testing
