#include "tests/support/osc_fixture.h"

#include <string>

namespace depthcap::osc::testing {

FrameMessage FixtureFrame(int k, int n) {
  FrameMessage m;
  m.frame_number = static_cast<uint64_t>(1000 + k);
  m.capture_time_us = 5000000 + 33333 * static_cast<int64_t>(k);
  UserFrame u;
  u.user_id = 1;
  for (int j = 0; j < static_cast<int>(kJointCount); ++j) {
    JointState& s = u.skeleton.joints[static_cast<size_t>(j)];
    s.position = {static_cast<float>(100 * j - 700 + k), static_cast<float>(1000 - 50 * j),
                  static_cast<float>(2500 + 10 * k)};
    s.confidence = (j + k) % 5 == 0 ? 0.25f : 1.0f;
  }
  if (k >= 3) {
    u.matched = true;
    u.motion_name = "fixture_motion_" + std::to_string(k % 3);
    u.action = "high arm wave";
    u.progress = n > 1 ? static_cast<float>(k) / static_cast<float>(n - 1) : 0.0f;
    u.match_cost = 0.5f;
    u.match_confidence = 0.75f;
  }
  m.users.push_back(u);
  return m;
}

}  // namespace depthcap::osc::testing
