#include "lib/performer/render.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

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

// Pixels an axis-aligned camera-frame box can cover (conservative); empty when it
// lies behind the camera, the whole image when it reaches past the near plane.
PixelRect ProjectedRect(const Intrinsics& k, int width, int height, Vec3 lo, Vec3 hi) {
  PixelRect out;
  if (hi.z <= kNear) return out;
  double umin = 0, umax = width - 1, vmin = 0, vmax = height - 1;
  if (lo.z > kNear) {
    umin = k.cx + k.fx * lo.x / (lo.x < 0 ? lo.z : hi.z);
    umax = k.cx + k.fx * hi.x / (hi.x > 0 ? lo.z : hi.z);
    vmin = k.cy - k.fy * hi.y / (hi.y > 0 ? lo.z : hi.z);
    vmax = k.cy - k.fy * lo.y / (lo.y < 0 ? lo.z : hi.z);
  }
  out.u0 = static_cast<int>(std::max(0.0, std::floor(umin)));
  out.u1 = static_cast<int>(std::min(width - 1.0, std::ceil(umax)));
  out.v0 = static_cast<int>(std::max(0.0, std::floor(vmin)));
  out.v1 = static_cast<int>(std::min(height - 1.0, std::ceil(vmax)));
  return out;
}

PixelRect SphereRect(const Intrinsics& k, int width, int height, Vec3 c, double r) {
  return ProjectedRect(k, width, height, c - Vec3{r, r, r}, c + Vec3{r, r, r});
}

PixelRect Union(const PixelRect& a, const PixelRect& b) {
  if (a.u1 < a.u0 || a.v1 < a.v0) return b;
  if (b.u1 < b.u0 || b.v1 < b.v0) return a;
  return {std::min(a.u0, b.u0), std::max(a.u1, b.u1), std::min(a.v0, b.v0), std::max(a.v1, b.v1)};
}

// A capsule is the convex hull of its end spheres, and so is its image (perspective
// keeps straight lines straight in front of the camera).
PixelRect SolidRect(const Intrinsics& k, int width, int height, const Capsule& c) {
  if (std::min(c.a.z, c.b.z) - c.radius <= kNear) return SphereRect(k, width, height, (c.a + c.b) * 0.5, 1e9);
  return Union(SphereRect(k, width, height, c.a, c.radius), SphereRect(k, width, height, c.b, c.radius));
}

PixelRect SolidRect(const Intrinsics& k, int width, int height, const Ellipsoid& e) {
  Vec3 half;
  double* h[3] = {&half.x, &half.y, &half.z};
  for (int c = 0; c < 3; ++c) {  // the box around an ellipsoid: sqrt(sum (semi_i * axis_i[c])^2)
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const double a[3] = {e.axis[i].x, e.axis[i].y, e.axis[i].z};
      s += (e.semi[i] * a[c]) * (e.semi[i] * a[c]);
    }
    *h[c] = std::sqrt(s);
  }
  return ProjectedRect(k, width, height, e.center - half, e.center + half);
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

// Z-buffers one solid of person `id` into `nearest` (camera-frame depth, mm; +inf =
// empty) and `owner` (the id of the person nearest so far).
template <typename Solid>
void CastSolid(const Solid& s, uint8_t id, const Intrinsics& k, int width, int height, const std::vector<double>& rx,
               const std::vector<double>& ry, std::vector<double>& nearest, std::vector<uint8_t>& owner) {
  const PixelRect rect = SolidRect(k, width, height, s);
  const Vec3 origin{0, 0, 0};
  for (int v = rect.v0; v <= rect.v1; ++v) {
    for (int u = rect.u0; u <= rect.u1; ++u) {
      const double t = RayHit(s, origin, {rx[static_cast<size_t>(u)], ry[static_cast<size_t>(v)], 1.0});
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
      if (t > kNear && t < nearest[i]) nearest[i] = t, owner[i] = id;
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
  MultiPerformerFrame m = RenderPeople({PerformerInstance{shape, pose, where}}, seed, apply_sensor);
  PerformerFrame out;
  out.frame = std::move(m.frame);
  out.truth = m.truth.front();
  out.mask = std::move(m.visible.front());
  return out;
}

MultiPerformerFrame PerformerRenderer::RenderPeople(const std::vector<PerformerInstance>& people, uint32_t seed,
                                                    bool apply_sensor) const {
  assert(people.size() <= kMaxPerformers);
  const size_t pixels = ideal_room_.depth_mm.size();
  std::vector<double> nearest(pixels, std::numeric_limits<double>::infinity());
  std::vector<uint8_t> owner(pixels, 0);
  MultiPerformerFrame out;
  for (size_t p = 0; p < people.size(); ++p) {
    const PerformerInstance& person = people[p];
    const Pose cam = BodyToCamera(person.pose, person.where, room_);
    const Frames axes = BodyAxes(person.where, room_);
    const BodySolids solids = SolidsOf(person.shape, cam, axes.up, axes.forward);
    const uint8_t id = static_cast<uint8_t>(p + 1);
    for (const Capsule& c : solids.capsules) CastSolid(c, id, k_, width_, height_, ray_x_, ray_y_, nearest, owner);
    for (const Ellipsoid& e : solids.ellipsoids) CastSolid(e, id, k_, width_, height_, ray_x_, ray_y_, nearest, owner);
    out.truth.push_back(TruthSkeleton(cam, k_));
    out.visible.emplace_back(width_, height_);
  }

  out.frame = ideal_room_;
  out.person_index.assign(pixels, 0);
  for (size_t i = 0; i < pixels; ++i) {
    if (!(nearest[i] < 65535.0)) continue;
    const uint16_t z = static_cast<uint16_t>(std::lround(nearest[i]));
    uint16_t& room_z = out.frame.depth_mm[i];
    if (z == 0 || (room_z != 0 && room_z <= z)) continue;
    room_z = z;
    out.person_index[i] = owner[i];
    out.visible[owner[i] - 1u].data[i] = 1;
  }
  if (apply_sensor) ApplySensorModel(out.frame, room_.sensor, seed, nullptr);
  return out;
}

uint32_t FrameSeed(uint32_t sequence_seed, uint64_t frame_index) {
  uint64_t x = (static_cast<uint64_t>(sequence_seed) << 32) ^ (frame_index + 0x9E3779B97F4A7C15ull);
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return static_cast<uint32_t>((x ^ (x >> 31)) >> 32);
}

}  // namespace depthcap
