#include "lib/synth/people.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace depthcap {
namespace {

constexpr double kPi = 3.14159265358979323846;

double Quantile(std::vector<float>& x, double q) {
  const size_t i = static_cast<size_t>(q * static_cast<double>(x.size() - 1));
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(i), x.end());
  return static_cast<double>(x[i]);
}

Point3 Add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

// The target pixels (centres) one source pixel covers once re-projected at `q` with
// `scale` times its size: [first, last] per axis, possibly empty.
struct Footprint {
  int u0, u1, v0, v1;
};
Footprint Cover(const Point2& q, double scale) {
  const double h = scale / 2;
  return {static_cast<int>(std::ceil(q.u - h)), static_cast<int>(std::ceil(q.u + h)) - 1,
          static_cast<int>(std::ceil(q.v - h)), static_cast<int>(std::ceil(q.v + h)) - 1};
}

// Splats person `index` into `out` (z-buffered against what is there); `owner` holds
// per pixel the person that wrote it last (-1: the room).
void Splat(const PersonPlacement& p, int index, const RoomSpec& room, PeopleComposite* out, std::vector<int>* owner) {
  const DepthFrame& d = *p.depth;
  const Point3 move = WorldToCameraVector(room, p.move_world_mm);
  DepthFrame& f = out->frame;
  for (int v = 0; v < d.height; ++v) {
    for (int u = 0; u < d.width; ++u) {
      const uint16_t z = d.at(u, v);
      if (z == 0) continue;
      const Point3 at = Add(Unproject(d.intrinsics, static_cast<float>(u), static_cast<float>(v), z), move);
      if (at.z < 1.0f || at.z > 65535.0f) continue;
      const uint16_t nz = static_cast<uint16_t>(std::lround(at.z));
      const Footprint fp = Cover(Project(f.intrinsics, at), static_cast<double>(z) / at.z);
      for (int tv = std::max(fp.v0, 0); tv <= std::min(fp.v1, f.height - 1); ++tv) {
        for (int tu = std::max(fp.u0, 0); tu <= std::min(fp.u1, f.width - 1); ++tu) {
          const size_t i = f.index(tu, tv);
          if (f.depth_mm[i] != 0 && f.depth_mm[i] <= nz) continue;
          f.depth_mm[i] = nz;
          (*owner)[i] = index;
        }
      }
    }
  }
}

}  // namespace

FloorSpot PersonFloorSpot(const DepthFrame& person, const RoomSpec& room) {
  std::vector<float> heights, xs, zs;
  for (int v = 0; v < person.height; ++v) {
    for (int u = 0; u < person.width; ++u) {
      const uint16_t z = person.at(u, v);
      if (z == 0) continue;
      const Point3 w =
          CameraToWorld(room, Unproject(person.intrinsics, static_cast<float>(u), static_cast<float>(v), z));
      heights.push_back(w.y), xs.push_back(w.x), zs.push_back(w.z);
    }
  }
  assert(!heights.empty());
  return {Quantile(heights, 0.005), Quantile(xs, 0.5), Quantile(zs, 0.5)};
}

Point3 FloorMove(const FloorSpot& from, double x_mm, double z_mm) {
  return {static_cast<float>(x_mm - from.x_mm), static_cast<float>(-from.lowest_mm),
          static_cast<float>(z_mm - from.z_mm)};
}

Point3 WorldToCameraVector(const RoomSpec& room, const Point3& v) {
  const double th = room.camera_pitch_deg * kPi / 180.0;
  const double c = std::cos(th), s = std::sin(th);
  return {v.x, static_cast<float>(v.y * c + v.z * s), static_cast<float>(-v.y * s + v.z * c)};
}

Skeleton MoveSkeleton(const Skeleton& truth, const Point3& move_camera_mm, const Intrinsics& k) {
  Skeleton out = truth;
  for (JointState& j : out.joints) {
    if (j.confidence <= 0) continue;
    j.position = Add(j.position, move_camera_mm);
    if (j.position.z > 0) j.pixel = Project(k, j.position);
  }
  return out;
}

PeopleComposite CompositePeople(std::span<const PersonPlacement> people, const RoomSpec& room, uint32_t seed) {
  assert(!people.empty());
  const DepthFrame& first = *people[0].depth;
  PeopleComposite c;
  c.frame = RenderRoomIdeal(room, first.intrinsics, first.width, first.height);
  c.frame.frame_number = first.frame_number;
  c.frame.capture_time_us = first.capture_time_us;
  std::vector<int> owner(c.frame.depth_mm.size(), -1);
  for (size_t k = 0; k < people.size(); ++k) {
    assert(people[k].depth->width == first.width && people[k].depth->height == first.height);
    Splat(people[k], static_cast<int>(k), room, &c, &owner);
    const Point3 move = WorldToCameraVector(room, people[k].move_world_mm);
    c.skeletons.push_back(people[k].truth ? MoveSkeleton(*people[k].truth, move, first.intrinsics) : Skeleton{});
  }
  Mask measured(first.width, first.height);
  c.truth.assign(people.size(), Mask(first.width, first.height));
  for (size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0) continue;
    c.truth[static_cast<size_t>(owner[i])].data[i] = 1;
    measured.data[i] = 1;
  }
  ApplySensorModel(c.frame, room.sensor, seed, &measured);
  return c;
}

RoomSpec RoomForPeople(uint32_t seed, std::span<const FloorPosition> positions, double clearance_mm) {
  assert(!positions.empty());
  double mx = 0, mz = 0, far = 0;
  for (const FloorPosition& p : positions) mx += p.x_mm, mz += p.z_mm, far = std::max(far, p.z_mm);
  const double n = static_cast<double>(positions.size());
  RoomSpec room = RandomRoom(seed, mx / n, mz / n);
  auto blocks = [&](const RoomBox& b) {
    for (const FloorPosition& p : positions) {
      if (std::abs(p.x_mm - b.center_x_mm) <= b.width_mm / 2 + clearance_mm &&
          std::abs(p.z_mm - b.center_z_mm) <= b.depth_mm / 2 + clearance_mm)
        return true;
    }
    return false;
  };
  std::erase_if(room.boxes, blocks);
  room.back_wall_mm = std::max(room.back_wall_mm, far + 1000);
  return room;
}

}  // namespace depthcap
