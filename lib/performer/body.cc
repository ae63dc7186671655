#include "lib/performer/body.h"

#include <algorithm>
#include <cmath>

#include "lib/performer/vec3.h"

namespace depthcap {
namespace {

// A segment direction from LimbAngles-style angles in a frame (down, forward, out).
Vec3 SegmentDirection(float flex_deg, float abduct_deg, Vec3 down, Vec3 forward, Vec3 out) {
  const double f = Radians(flex_deg), a = Radians(abduct_deg);
  return (down * std::cos(a) + out * std::sin(a)) * std::cos(f) + forward * std::sin(f);
}

struct Limb {
  Vec3 base, middle, end;
};

Limb PlaceLimb(Vec3 base, const LimbAngles& a, double upper, double lower, Vec3 down, Vec3 forward, Vec3 out) {
  const Vec3 middle = base + SegmentDirection(a.upper_flex, a.upper_abduct, down, forward, out) * upper;
  const Vec3 end = middle + SegmentDirection(a.lower_flex, a.lower_abduct, down, forward, out) * lower;
  return {base, middle, end};
}

void SetLimb(Pose& p, Joint base, Joint middle, Joint end, const Limb& l) {
  p[base] = ToPoint3(l.base), p[middle] = ToPoint3(l.middle), p[end] = ToPoint3(l.end);
}

// Joints with the pelvis at the origin, before the feet are put on the floor.
Pose JointsAroundPelvis(const BodyDimensions& d, const PoseAngles& a) {
  const double bend = Radians(a.spine_bend_deg);
  const Vec3 up{0, std::cos(bend), std::sin(bend)}, forward{0, -std::sin(bend), std::cos(bend)};
  const Vec3 right{1, 0, 0}, left{-1, 0, 0};
  Pose p;
  const Vec3 neck = up * d.pelvis_to_neck;
  p[Joint::kTorso] = ToPoint3(up * d.pelvis_to_torso);
  p[Joint::kNeck] = ToPoint3(neck);
  p[Joint::kHead] = ToPoint3(neck + up * d.neck_to_head);
  const Vec3 trunk_down = up * -1.0;
  SetLimb(
      p, Joint::kLeftShoulder, Joint::kLeftElbow, Joint::kLeftHand,
      PlaceLimb(neck + left * d.shoulder_half_width, a.left_arm, d.upper_arm, d.forearm, trunk_down, forward, left));
  SetLimb(
      p, Joint::kRightShoulder, Joint::kRightElbow, Joint::kRightHand,
      PlaceLimb(neck + right * d.shoulder_half_width, a.right_arm, d.upper_arm, d.forearm, trunk_down, forward, right));
  const Vec3 down{0, -1, 0}, ahead{0, 0, 1};
  SetLimb(p, Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftFoot,
          PlaceLimb(left * d.hip_half_width, a.left_leg, d.thigh, d.shin, down, ahead, left));
  SetLimb(p, Joint::kRightHip, Joint::kRightKnee, Joint::kRightFoot,
          PlaceLimb(right * d.hip_half_width, a.right_leg, d.thigh, d.shin, down, ahead, right));
  return p;
}

void Translate(Pose& p, Vec3 by) {
  for (Point3& j : p.joints) j = ToPoint3(ToVec3(j) + by);
}

// Moves the pose so that its lower foot stands on the floor; horizontally, the feet
// are pulled towards where the rest pose has them, the lower foot weighing most.
void PutOnFloor(Pose& p, const Pose& rest, double ankle_height) {
  const Vec3 l = ToVec3(p[Joint::kLeftFoot]), r = ToVec3(p[Joint::kRightFoot]);
  const double left_weight = 1.0 / (1.0 + std::exp((l.y - r.y) / 20.0));
  const Vec3 to_rest_l = ToVec3(rest[Joint::kLeftFoot]) - l, to_rest_r = ToVec3(rest[Joint::kRightFoot]) - r;
  Vec3 shift = to_rest_l * left_weight + to_rest_r * (1.0 - left_weight);
  shift.y = ankle_height - std::min(l.y, r.y);
  Translate(p, shift);
}

LimbAngles BlendLimb(const LimbAngles& a, const LimbAngles& b, float w) {
  auto mix = [w](float x, float y) { return x + (y - x) * w; };
  return {mix(a.upper_flex, b.upper_flex), mix(a.upper_abduct, b.upper_abduct), mix(a.lower_flex, b.lower_flex),
          mix(a.lower_abduct, b.lower_abduct)};
}

}  // namespace

BodyDimensions DimensionsOf(const BodyShape& s) {
  const double h = s.height_mm, g = s.girth;
  BodyDimensions d{};
  d.ankle_height = 0.039 * h, d.shin = 0.246 * h, d.thigh = 0.245 * h, d.hip_half_width = 0.052 * h;
  d.pelvis_to_torso = 0.150 * h, d.pelvis_to_neck = 0.288 * h, d.neck_to_head = 0.117 * h;
  d.shoulder_half_width = s.shoulder_width_mm > 0 ? s.shoulder_width_mm / 2 : 0.13 * h;
  d.upper_arm = 0.186 * h, d.forearm = 0.190 * h;
  d.head_radius_x = 0.050 * h, d.head_radius_y = 0.065 * h, d.head_radius_z = 0.058 * h;
  d.trunk_radius_x = 0.100 * h * g, d.trunk_radius_z = 0.065 * h * g;
  d.neck_radius = 0.030 * h * g, d.upper_arm_radius = 0.026 * h * g, d.forearm_radius = 0.021 * h * g;
  d.hand_radius = 0.028 * h, d.thigh_radius = 0.044 * h * g, d.shin_radius = 0.031 * h * g;
  d.foot_radius = 0.025 * h, d.foot_length = 0.13 * h;
  return d;
}

PoseAngles RestAngles() {
  PoseAngles a;
  a.left_arm = {0, 8, 5, 8};
  a.right_arm = {0, 8, 5, 8};
  return a;
}

Pose PoseFromAngles(const BodyShape& shape, const PoseAngles& angles) {
  const BodyDimensions d = DimensionsOf(shape);
  Pose rest = JointsAroundPelvis(d, RestAngles());
  Translate(rest, {0, d.ankle_height - std::min(rest[Joint::kLeftFoot].y, rest[Joint::kRightFoot].y), 0});
  Pose p = JointsAroundPelvis(d, angles);
  PutOnFloor(p, rest, d.ankle_height);
  Translate(p, ToVec3(angles.root_offset) * (shape.height_mm / 1750.0));
  return p;
}

PoseAngles BlendAngles(const PoseAngles& a, const PoseAngles& b, float w) {
  PoseAngles out;
  out.root_offset = ToPoint3(ToVec3(a.root_offset) + (ToVec3(b.root_offset) - ToVec3(a.root_offset)) * w);
  out.spine_bend_deg = a.spine_bend_deg + (b.spine_bend_deg - a.spine_bend_deg) * w;
  out.left_arm = BlendLimb(a.left_arm, b.left_arm, w), out.right_arm = BlendLimb(a.right_arm, b.right_arm, w);
  out.left_leg = BlendLimb(a.left_leg, b.left_leg, w), out.right_leg = BlendLimb(a.right_leg, b.right_leg, w);
  return out;
}

}  // namespace depthcap
