#include "app/depthcap/synthetic_frames.h"

#include <string>

#include "lib/forest/rng.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"

namespace depthcap::app {
namespace {

float Uniform(forest::Rng& rng, int lo, int hi) { return static_cast<float>(rng.Between(lo, hi)); }

// Random poses (degrees, LimbAngles' conventions): not motions anyone plays, but
// the arm and leg directions between them that nine motions leave out.

// An arm: the upper arm anywhere in front, beside or above; the forearm bent forward
// from it by 0..140 degrees.
LimbAngles RandomArm(forest::Rng& rng) {
  LimbAngles a;
  a.upper_flex = Uniform(rng, -40, 170);
  a.upper_abduct = Uniform(rng, 0, 170);
  a.lower_flex = a.upper_flex + Uniform(rng, 0, 140);
  a.lower_abduct = a.upper_abduct + Uniform(rng, -20, 20);
  return a;
}

// A leg: mostly near standing, sometimes lifted; the knee bent backward by 0..120.
LimbAngles RandomLeg(forest::Rng& rng) {
  LimbAngles a;
  const bool lifted = rng.Below(3) == 0;
  a.upper_flex = lifted ? Uniform(rng, -25, 95) : Uniform(rng, -10, 20);
  a.upper_abduct = lifted ? Uniform(rng, 0, 50) : Uniform(rng, 0, 12);
  a.lower_flex = a.upper_flex - (lifted ? Uniform(rng, 0, 120) : Uniform(rng, 0, 25));
  a.lower_abduct = a.upper_abduct + Uniform(rng, -10, 10);
  return a;
}

// The trunk bowed by up to 60 degrees in a quarter of the poses, else up to 10.
PoseAngles RandomAngles(forest::Rng& rng) {
  PoseAngles a = RestAngles();
  a.spine_bend_deg = rng.Below(4) == 0 ? Uniform(rng, 0, 60) : Uniform(rng, 0, 10);
  a.left_arm = RandomArm(rng), a.right_arm = RandomArm(rng);
  a.left_leg = RandomLeg(rng), a.right_leg = RandomLeg(rng);
  return a;
}

// Anywhere in front of the camera a person of MSR Action3D's distances may stand
// (x -600..600 mm, z 2200..3600 mm), facing it within 30 degrees.
Placement RandomPlacement(forest::Rng& rng) {
  Placement where;
  where.x_mm = static_cast<double>(rng.Between(-600, 600));
  where.z_mm = static_cast<double>(rng.Between(2200, 3600));
  where.facing_deg = static_cast<double>(rng.Between(-30, 30));
  return where;
}

// One motion's frames, every height and phase; *stream numbers the frames' random
// streams across motions. Returns the frames visited.
size_t VisitMotion(const MotionClip& motion, const SyntheticTrainingOptions& options, uint64_t* stream,
                   const std::function<void(const DepthFrame&, const Mask&, const Skeleton&)>& visit) {
  size_t visited = 0;
  for (double height : options.heights_mm) {
    BodyShape body = motion.body;
    body.height_mm = height;
    for (int i = 0; i < options.phases; ++i, ++*stream) {
      forest::Rng rng(forest::SubSeed(options.seed, *stream));
      const Placement where = RandomPlacement(rng);
      const auto room_seed = static_cast<uint32_t>(rng.Next());
      const PerformerRenderer renderer(RandomRoom(room_seed, where.x_mm, where.z_mm), 320, 240);
      const double t = motion.duration_s * (i + 0.5) / options.phases;
      const bool random_pose =
          options.random_pose_every == 1 || (options.random_pose_every > 1 && i % options.random_pose_every == 1);
      const Pose pose = random_pose ? PoseFromAngles(body, RandomAngles(rng)) : SampleMotion(motion, t);
      const PerformerFrame f = renderer.Render(body, pose, where, FrameSeed(room_seed, static_cast<uint64_t>(i)));
      const Result<Segmentation> person = SegmentPerson(f.frame);
      if (!person.ok()) continue;
      visit(f.frame, person->mask, f.truth);
      ++visited;
    }
  }
  return visited;
}

}  // namespace

size_t ForEachSyntheticTrainingFrame(
    const SyntheticTrainingOptions& options,
    const std::function<void(const DepthFrame& frame, const Mask& mask, const Skeleton& truth)>& visit) {
  size_t visited = 0;
  uint64_t stream = 0;
  for (const std::string& name : MotionNames()) {
    Result<MotionClip> motion = ProceduralMotion(name);
    if (motion.ok()) visited += VisitMotion(*motion, options, &stream, visit);
  }
  for (const MotionClip& motion : options.extra_motions) visited += VisitMotion(motion, options, &stream, visit);
  return visited;
}

}  // namespace depthcap::app
