#include "lib/core/skeleton.h"

namespace depthcap {
namespace {
constexpr std::array<std::string_view, kJointCount> kNames = {
    "head",   "neck",  "torso",  "l_shoulder", "l_elbow", "l_hand", "r_shoulder", "r_elbow",
    "r_hand", "l_hip", "l_knee", "l_foot",     "r_hip",   "r_knee", "r_foot"};
}  // namespace

std::string_view JointName(Joint j) { return kNames[static_cast<size_t>(j)]; }

bool JointFromName(std::string_view name, Joint* out) {
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) {
      *out = static_cast<Joint>(i);
      return true;
    }
  }
  return false;
}

bool HasEveryJoint(const Skeleton& s) {
  for (const JointState& j : s.joints) {
    if (!(j.confidence > 0)) return false;
  }
  return true;
}

}  // namespace depthcap
