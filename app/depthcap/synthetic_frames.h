// Training frames of the synthetic performer with their exact joints, for the joint
// model a product may ship (depthcap train-pose --synthetic): no recording of a real
// person is needed, only lib/performer's built-in motions in lib/synth's rooms.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/performer/motion.h"

namespace depthcap::app {

struct SyntheticTrainingOptions {
  // The performers' sizes, floor to head top: their solids' radii; a motion's frames
  // keep its own body's bones (1750 mm), a random pose's are this size's. (Motion
  // frames with bones of these sizes measured 1.2 mm better poses but 9.8 points
  // fewer actions recognised: docs/forest.md, "Random poses".)
  std::vector<double> heights_mm{1500, 1650, 1750, 1850};
  int phases = 40;  // frames per motion loop and height
  // Every Nth of them (phases 1, N + 1, 2N + 1, ...) a random pose of the same body
  // instead of the motion's (the limbs anywhere a joint allows); 0: none.
  int random_pose_every = 2;
  uint32_t seed = 1;  // rooms, placements, facing, sensor noise
  // Motions rendered after the built-in ones, the same way (heights, phases, random
  // poses): BVH clips (MotionFromBvh, in place). A sampled motion's height rescales
  // its poses, bones and all. The built-in motions' frames stay the same with or
  // without them (their random streams come first).
  std::vector<MotionClip> extra_motions;
};

// For every built-in motion, then every extra motion, height and phase i of `phases`
// (t = duration * (i + 0.5) / phases, or a random pose: random_pose_every): the
// performer at a random place (x -600..600 mm, z 2200..3600 mm, facing -30..30
// degrees) in a random room, 320x240 with the Kinect v1 sensor model; the person's
// mask is SegmentPerson's, as at inference, and a frame where it finds no person is
// skipped. Calls visit(frame, mask, truth); returns the frames visited.
// Deterministic for the options (lib/forest's generator, no std:: distributions).
size_t ForEachSyntheticTrainingFrame(
    const SyntheticTrainingOptions& options,
    const std::function<void(const DepthFrame& frame, const Mask& mask, const Skeleton& truth)>& visit);

}  // namespace depthcap::app
