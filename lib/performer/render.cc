#include "lib/performer/render.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "lib/performer/shapes.h"
#include "lib/performer/vec3.h"

namespace depthcap {
namespace {

constexpr double kNear = 1.0;  // mm: nothing nearer than this (or behind) is drawn

struct Frames {
  Vec3 right, up, forward;  // the body's axes, camera frame
};

// World frame (room.h) to camera frame: undo the height and pitch.
Vec3 WorldToCamera(const RoomSpec& room, Vec3 w, bool is_direction) {
  const double th = Radians(room.camera_pitch_deg);
  const double y = w.y - (is_direction ? 0.0 : room.camera_height_mm);
  return {w.x, y * std::cos(th) + w.z * std::sin(th), -y * std::sin(th) + w.z * std::cos(th)};
}

Frames BodyAxes(const Placement& where, const RoomSpec& room) {
  const double f = Radians(where.facing_deg);
  return {WorldToCamera(room, {std::cos(f), 0, std::sin(f)}, true), WorldToCamera(room, {0, 1, 0}, true),
          WorldToCamera(room, {std::sin(f), 0, -std::cos(f)}, true)};
}

struct PixelRect {
  int u0 = 0, u1 = -1, v0 = 0, v1 = -1;  // inclusive
};

// Pixels the sphere can cover (conservative); empty when it lies behind the camera.
PixelRect ProjectedRect(const Intrinsics& k, int width, int height, Vec3 c, double r) {
  PixelRect out;
  const double zmin = c.z - r, zmax = c.z + r;
  if (zmax <= kNear) return out;
  double umin = 0, umax = width - 1, vmin = 0, vmax = height - 1;
  if (zmin > kNear) {
    const double xl = c.x - r, xh = c.x + r, yl = c.y - r, yh = c.y + r;
    umin = k.cx + k.fx * xl / (xl < 0 ? zmin : zmax);
    umax = k.cx + k.fx * xh / (xh > 0 ? zmin : zmax);
    vmin = k.cy - k.fy * yh / (yh > 0 ? zmin : zmax);
    vmax = k.cy - k.fy * yl / (yl < 0 ? zmin : zmax);
  }
  out.u0 = static_cast<int>(std::max(0.0, std::floor(umin)));
  out.u1 = static_cast<int>(std::min(width - 1.0, std::ceil(umax)));
  out.v0 = static_cast<int>(std::max(0.0, std::floor(vmin)));
  out.v1 = static_cast<int>(std::min(height - 1.0, std::ceil(vmax)));
  return out;
}

}  // namespace

PerformerRenderer::PerformerRenderer(const RoomSpec& room, int width, int height)
    : room_(room), k_(Intrinsics::KinectV1(width, height)), width_(width), height_(height) {
  assert(width > 0 && height > 0);
  ideal_room_ = RenderRoomIdeal(room_, k_, width_, height_);
  ray_x_.resize(static_cast<size_t>(width_));
  ray_y_.resize(static_cast<size_t>(height_));
  for (int u = 0; u < width_; ++u) ray_x_[static_cast<size_t>(u)] = (u - k_.cx) / k_.fx;
  for (int v = 0; v < height_; ++v) ray_y_[static_cast<size_t>(v)] = (k_.cy - v) / k_.fy;
}

Pose BodyToCamera(const Pose& pose, const Placement& where, const RoomSpec& room) {
  const Frames axes = BodyAxes(where, room);
  const Vec3 origin = WorldToCamera(room, {where.x_mm, 0, where.z_mm}, false);
  Pose out;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Vec3 b = ToVec3(pose.joints[j]);
    out.joints[j] = ToPoint3(origin + axes.right * b.x + axes.up * b.y + axes.forward * b.z);
  }
  return out;
}

namespace {

// Z-buffers one solid into `nearest` (camera-frame depth, mm; +inf = empty).
template <typename Solid>
void CastSolid(const Solid& s, const Intrinsics& k, int width, int height, const std::vector<double>& rx,
               const std::vector<double>& ry, std::vector<double>& nearest) {
  Vec3 c;
  double r = 0;
  BoundingSphere(s, &c, &r);
  const PixelRect rect = ProjectedRect(k, width, height, c, r);
  const Vec3 origin{0, 0, 0};
  for (int v = rect.v0; v <= rect.v1; ++v) {
    for (int u = rect.u0; u <= rect.u1; ++u) {
      const double t = RayHit(s, origin, {rx[static_cast<size_t>(u)], ry[static_cast<size_t>(v)], 1.0});
      double& z = nearest[static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u)];
      if (t > kNear && t < z) z = t;
    }
  }
}

Skeleton TruthSkeleton(const Pose& camera_pose, const Intrinsics& k) {
  Skeleton s;
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState& js = s.joints[j];
    js.position = camera_pose.joints[j];
    if (js.position.z > 0) js.pixel = Project(k, js.position), js.confidence = 1;
  }
  return s;
}

}  // namespace

PerformerFrame PerformerRenderer::Render(const BodyShape& shape, const Pose& pose, const Placement& where,
                                         uint32_t seed, bool apply_sensor) const {
  const Pose cam = BodyToCamera(pose, where, room_);
  const Frames axes = BodyAxes(where, room_);
  const BodySolids solids = SolidsOf(shape, cam, axes.up, axes.forward);
  std::vector<double> nearest(ideal_room_.depth_mm.size(), std::numeric_limits<double>::infinity());
  for (const Capsule& c : solids.capsules) CastSolid(c, k_, width_, height_, ray_x_, ray_y_, nearest);
  for (const Ellipsoid& e : solids.ellipsoids) CastSolid(e, k_, width_, height_, ray_x_, ray_y_, nearest);

  PerformerFrame out;
  out.frame = ideal_room_;
  out.mask = Mask(width_, height_);
  for (size_t i = 0; i < nearest.size(); ++i) {
    if (!(nearest[i] < 65535.0)) continue;
    const uint16_t z = static_cast<uint16_t>(std::lround(nearest[i]));
    uint16_t& room_z = out.frame.depth_mm[i];
    if (z == 0 || (room_z != 0 && room_z <= z)) continue;
    room_z = z;
    out.mask.data[i] = 1;
  }
  if (apply_sensor) ApplySensorModel(out.frame, room_.sensor, seed, nullptr);
  out.truth = TruthSkeleton(cam, k_);
  return out;
}

uint32_t FrameSeed(uint32_t sequence_seed, uint64_t frame_index) {
  uint64_t x = (static_cast<uint64_t>(sequence_seed) << 32) ^ (frame_index + 0x9E3779B97F4A7C15ull);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return static_cast<uint32_t>((x ^ (x >> 31)) >> 32);
}

}  // namespace depthcap
