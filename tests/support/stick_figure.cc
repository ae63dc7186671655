#include "tests/support/stick_figure.h"

#include <algorithm>
#include <cmath>

namespace depthcap::testing {
namespace {

float DistanceToSegment(float u, float v, Point2 a, Point2 b) {
  const float du = b.u - a.u, dv = b.v - a.v;
  const float len2 = du * du + dv * dv;
  float t = len2 > 0 ? ((u - a.u) * du + (v - a.v) * dv) / len2 : 0;
  t = std::clamp(t, 0.0f, 1.0f);
  return std::hypot(u - (a.u + t * du), v - (a.v + t * dv));
}

void Capsule(Point2 a, Point2 b, float r, float depth_mm, DepthFrame* frame, Mask* mask) {
  for (int v = 0; v < mask->height; ++v) {
    for (int u = 0; u < mask->width; ++u) {
      if (DistanceToSegment(static_cast<float>(u), static_cast<float>(v), a, b) > r) continue;
      mask->at(u, v) = 1;
      frame->at(u, v) = static_cast<uint16_t>(depth_mm);
    }
  }
}

void Limb(const StickFigure& f, Joint root, Joint middle, Joint end, float r, float depth_mm, DepthFrame* frame,
          Mask* mask) {
  Capsule(f[root], f[middle], r, depth_mm, frame, mask);
  Capsule(f[middle], f[end], r, depth_mm, frame, mask);
}

}  // namespace

StickFigure ArmsOutFigure() {
  StickFigure f;
  f[Joint::kHead] = {160, 40};
  f[Joint::kNeck] = {160, 60};
  f[Joint::kTorso] = {160, 92};
  f[Joint::kLeftShoulder] = {140, 65};
  f[Joint::kRightShoulder] = {180, 65};
  f[Joint::kLeftElbow] = {110, 65};
  f[Joint::kRightElbow] = {210, 65};
  f[Joint::kLeftHand] = {80, 65};
  f[Joint::kRightHand] = {240, 65};
  f[Joint::kLeftHip] = {149, 122};
  f[Joint::kRightHip] = {171, 122};
  f[Joint::kLeftKnee] = {140, 165};
  f[Joint::kRightKnee] = {180, 165};
  f[Joint::kLeftFoot] = {132, 208};
  f[Joint::kRightFoot] = {188, 208};
  return f;
}

StickFigure Scaled(StickFigure f, float s) {
  for (Point2& p : f.joints) p = Point2{p.u * s, p.v * s};
  f.limb_radius *= s;
  f.head_radius *= s;
  f.torso_half_width *= s;
  return f;
}

void DrawFigure(const StickFigure& f, float depth_mm, DepthFrame* frame, Mask* mask) {
  const float top = f[Joint::kNeck].v, bottom = f[Joint::kLeftHip].v + f.limb_radius;
  for (int v = static_cast<int>(top); v <= static_cast<int>(bottom); ++v) {
    Capsule(Point2{f[Joint::kNeck].u - f.torso_half_width, static_cast<float>(v)},
            Point2{f[Joint::kNeck].u + f.torso_half_width, static_cast<float>(v)}, 0.5f, depth_mm, frame, mask);
  }
  Capsule(f[Joint::kHead], f[Joint::kNeck], f.head_radius * 0.6f, depth_mm, frame, mask);
  Capsule(f[Joint::kHead], f[Joint::kHead], f.head_radius, depth_mm, frame, mask);
  Limb(f, Joint::kLeftShoulder, Joint::kLeftElbow, Joint::kLeftHand, f.limb_radius, depth_mm, frame, mask);
  Limb(f, Joint::kRightShoulder, Joint::kRightElbow, Joint::kRightHand, f.limb_radius, depth_mm, frame, mask);
  const float leg_r = f.limb_radius * 1.4f;
  Limb(f, Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftFoot, leg_r, depth_mm, frame, mask);
  Limb(f, Joint::kRightHip, Joint::kRightKnee, Joint::kRightFoot, leg_r, depth_mm, frame, mask);
}

}  // namespace depthcap::testing
