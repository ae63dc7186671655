// An articulated body for the synthetic performer: the 15 joints of lib/core/skeleton.h
// driven by a few joint angles, sized by a BodyShape.
//
// Body frame (mm): origin on the floor under the pelvis of the rest pose; x to the
// person's right, y up, z the way the person faces. Feet rest at y = ankle height.
// Thread-safety: pure functions.
#pragma once

#include <array>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"

namespace depthcap {

struct BodyShape {
  double height_mm = 1750;       // floor to the top of the head, standing straight
  double girth = 1.0;            // scale on every limb and trunk radius (1 = average)
  double shoulder_width_mm = 0;  // between the shoulder joints; 0 = 0.26 * height
};

// Segment lengths and radii derived from a BodyShape (anthropometric proportions).
struct BodyDimensions {
  double ankle_height, shin, thigh, hip_half_width;
  double pelvis_to_torso, pelvis_to_neck, neck_to_head;  // along the spine
  double shoulder_half_width, upper_arm, forearm;        // forearm: elbow to hand centre
  double head_radius_x, head_radius_y, head_radius_z;    // head ellipsoid semi-axes
  double trunk_radius_x, trunk_radius_z;                 // trunk ellipsoid semi-axes
  double neck_radius, upper_arm_radius, forearm_radius, hand_radius;
  double thigh_radius, shin_radius, foot_radius, foot_length;
};
BodyDimensions DimensionsOf(const BodyShape& shape);

// 15 joint positions in the body frame, mm.
struct Pose {
  std::array<Point3, kJointCount> joints{};
  Point3& operator[](Joint j) { return joints[static_cast<size_t>(j)]; }
  const Point3& operator[](Joint j) const { return joints[static_cast<size_t>(j)]; }
};

// One limb's two segments, each a direction given by two angles in degrees, relative
// to the trunk (arms) or the pelvis (legs). 0/0 hangs straight down; `flex` swings the
// segment forward (90 = pointing forward, negative = backward), `abduct` swings it
// outward, away from the body's midline (90 = horizontal sideways, 180 = straight up).
struct LimbAngles {
  float upper_flex = 0, upper_abduct = 0;  // upper arm or thigh
  float lower_flex = 0, lower_abduct = 0;  // forearm or shin
};

// A pose as joint angles. The feet are put on the floor automatically (the lower foot
// at ankle height, horizontally where the rest pose has it), then root_offset is
// added: a jump is root_offset.y > 0, a side step root_offset.x.
struct PoseAngles {
  Point3 root_offset;        // mm, body frame, scaled by height / 1750
  float spine_bend_deg = 0;  // trunk leaning forward about the hips (a bow)
  LimbAngles left_arm, right_arm, left_leg, right_leg;
};

// The rest pose: standing, arms hanging slightly away from the body.
PoseAngles RestAngles();

// Forward kinematics: the joints of `angles` for a body of `shape`. Bone lengths are
// those of DimensionsOf(shape) whatever the angles.
Pose PoseFromAngles(const BodyShape& shape, const PoseAngles& angles);

// Linear blend of two angle sets (w = 0 gives a, 1 gives b).
PoseAngles BlendAngles(const PoseAngles& a, const PoseAngles& b, float w);

}  // namespace depthcap
