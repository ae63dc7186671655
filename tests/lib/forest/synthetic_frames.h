// Synthetic frames with exact joints for the forest's tests: the built-in motions
// rendered by lib/performer into generated rooms, the person's mask the renderer's.
#pragma once

#include <string>
#include <vector>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/synth/room.h"

namespace depthcap::forest::testing {

struct SyntheticFrame {
  DepthFrame frame;
  Mask mask;
  Skeleton truth;
};

// `per_motion` frames of each built-in motion, at phases (i + phase) / per_motion of
// its loop, 320x240, in room RandomRoom(seed + k) for motion k, the performer
// `z_mm` from the camera.
inline std::vector<SyntheticFrame> RenderFrames(int per_motion, double phase, uint32_t seed, double z_mm = 2500) {
  std::vector<SyntheticFrame> out;
  uint32_t k = 0;
  for (const std::string& name : MotionNames()) {
    Result<MotionClip> motion = ProceduralMotion(name);
    if (!motion.ok()) continue;
    Placement where;
    where.z_mm = z_mm;
    const PerformerRenderer renderer(RandomRoom(seed + k, where.x_mm, where.z_mm), 320, 240);
    for (int i = 0; i < per_motion; ++i) {
      const double t = motion->duration_s * (i + phase) / per_motion;
      PerformerFrame f = renderer.Render(motion->body, SampleMotion(*motion, t), where, FrameSeed(seed + k, i));
      out.push_back({std::move(f.frame), std::move(f.mask), f.truth});
    }
    ++k;
  }
  return out;
}

}  // namespace depthcap::forest::testing
