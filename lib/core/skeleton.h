// Skeleton: the 15 joints depthcap produces (the set NiTE and OSCeleton use), in the
// project's camera frame (see depth_frame.h), millimetres.
//
// Left and right are the person's own: a person facing the camera has the right hand
// at larger X (on the image's right, Kinect images being mirrored).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "lib/core/depth_frame.h"

namespace depthcap {

enum class Joint : int {
  kHead = 0,
  kNeck,
  kTorso,
  kLeftShoulder,
  kLeftElbow,
  kLeftHand,
  kRightShoulder,
  kRightElbow,
  kRightHand,
  kLeftHip,
  kLeftKnee,
  kLeftFoot,
  kRightHip,
  kRightKnee,
  kRightFoot,
};
inline constexpr size_t kJointCount = 15;

// OSCeleton's name for a joint: "head", "neck", "torso", "l_shoulder", ... "r_foot".
std::string_view JointName(Joint j);
// The joint with the given OSCeleton name; false when there is none.
bool JointFromName(std::string_view name, Joint* out);

struct JointState {
  Point3 position;       // mm, camera frame
  Point2 pixel;          // where it lies in the depth image, pixels
  float confidence = 0;  // 0 = not found, 1 = measured; between: inferred
};

struct Skeleton {
  std::array<JointState, kJointCount> joints{};

  JointState& operator[](Joint j) { return joints[static_cast<size_t>(j)]; }
  const JointState& operator[](Joint j) const { return joints[static_cast<size_t>(j)]; }
};

// True when every joint has a confidence > 0. A ground-truth record without it is
// not a pose: a tracker that lost the person writes every joint at 0 (MSR Action3D
// does, for 0-5% of a subject's frames, mostly while bending), and such a frame can
// neither be enrolled as a pose nor score one.
bool HasEveryJoint(const Skeleton& s);

}  // namespace depthcap
