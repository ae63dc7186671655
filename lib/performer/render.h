// Renders synthetic performers (one or several) into a generated room as a Kinect
// v1-like depth frame, with the exact ground truth: each person's 15 joints and the
// pixels where that person is the nearest surface.
//
// Per frame: every body's capsules and ellipsoids are ray-cast, each only inside the
// image rectangle its bounding sphere projects to, z-buffered against each other and
// against the room's ideal depth (rendered once per renderer), then the room's sensor
// model (lib/synth/room.h: shadows, edge holes, noise growing with Z^2, disparity
// quantisation) is applied once to the whole frame. Deterministic for a seed.
// Thread-safety: Render() is const and may run on several threads at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/performer/body.h"
#include "lib/synth/room.h"

namespace depthcap {

// Where the body frame's origin stands on the room's floor (world frame of room.h,
// mm) and which way the person faces: 0 = towards the camera (the person's right
// hand at +X); 90 = facing +X.
struct Placement {
  double x_mm = 0;
  double z_mm = 2500;
  double facing_deg = 0;
};

struct PerformerFrame {
  DepthFrame frame;  // the room with the person, after the sensor model
  Skeleton truth;    // camera frame, mm; pixel by Project(); confidence 1 (0 if Z <= 0)
  Mask mask;         // pixels where the person is nearer than the room (before holes)
};

// One person of a several-person frame.
struct PerformerInstance {
  BodyShape shape;
  Pose pose;  // body frame
  Placement where;
};

inline constexpr size_t kMaxPerformers = 254;  // person indices 1..254 fit a byte

struct MultiPerformerFrame {
  DepthFrame frame;             // the room with every person, after the sensor model
  std::vector<Skeleton> truth;  // per person, as PerformerFrame::truth
  // Per person: the pixels where this person is the nearest surface, nearer than the
  // room and than every other person (before holes). Pairwise disjoint.
  std::vector<Mask> visible;
  // Per pixel (row-major, the frame's size): 0 = no person, k + 1 = person k; the
  // union of `visible`.
  std::vector<uint8_t> person_index;
};

class PerformerRenderer {
 public:
  // Intrinsics::KinectV1(width, height). REQUIRES: width, height > 0.
  PerformerRenderer(const RoomSpec& room, int width, int height);

  const RoomSpec& room() const { return room_; }
  const Intrinsics& intrinsics() const { return k_; }

  // One frame of `pose` (body frame) for a body of `shape` standing at `where`.
  // apply_sensor = false gives the ideal depth (no noise, holes or quantisation).
  // The same as RenderPeople() with that one person.
  PerformerFrame Render(const BodyShape& shape, const Pose& pose, const Placement& where, uint32_t seed,
                        bool apply_sensor = true) const;

  // One frame of several people. Where two people cover a pixel the nearer one is
  // drawn (exactly equal depths: the one listed first). REQUIRES: people.size() <=
  // kMaxPerformers.
  MultiPerformerFrame RenderPeople(const std::vector<PerformerInstance>& people, uint32_t seed,
                                   bool apply_sensor = true) const;

 private:
  RoomSpec room_;
  Intrinsics k_;
  int width_, height_;
  DepthFrame ideal_room_;
  std::vector<double> ray_x_, ray_y_;  // camera-frame ray direction per column / row (z = 1)
};

// The joints of a body-frame pose in the camera frame of `room`, mm.
Pose BodyToCamera(const Pose& pose, const Placement& where, const RoomSpec& room);

// A per-frame sensor seed from a sequence seed (frames of one sequence get
// independent noise).
uint32_t FrameSeed(uint32_t sequence_seed, uint64_t frame_index);

}  // namespace depthcap
