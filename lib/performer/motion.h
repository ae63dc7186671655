// Motions for the synthetic performer: loops of keyframed joint angles (procedural)
// or of sampled poses (from BVH motion capture), sampled at any time.
// Thread-safety: values and pure functions.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/performer/body.h"

namespace depthcap {

struct Keyframe {
  double time_s = 0;  // from the start of the loop
  PoseAngles angles;
};

struct Motion {
  std::string name;
  double duration_s = 0;  // one loop; sampling wraps t into [0, duration)
  BodyShape body;         // the performer; for sampled motions its height rescales the poses

  // Procedural: keyframes in increasing time within [0, duration); the loop returns
  // from the last to the first. Interpolated with a cosine ease (C1, no overshoot).
  std::vector<Keyframe> keyframes;

  // Sampled: poses (body frame, mm) of a performer native_height_mm tall, one every
  // frame_time_s; interpolated linearly. Used when `keyframes` is empty.
  std::vector<Pose> frames;
  double frame_time_s = 0;
  double native_height_mm = 0;
};

// The procedural motions: "high_wave", "both_arms_up", "squat", "front_kick",
// "punch", "side_step", "bow", "jump", "idle".
const std::vector<std::string>& MotionNames();

// The procedural motion `name` for the default BodyShape; NotFound (listing the
// names) when there is none.
Result<Motion> ProceduralMotion(const std::string& name);

// The pose at t_seconds (any real t: the motion loops). REQUIRES: the motion has
// keyframes or frames.
Pose SampleMotion(const Motion& motion, double t_seconds);

}  // namespace depthcap
