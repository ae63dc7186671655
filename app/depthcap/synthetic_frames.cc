#include "app/depthcap/synthetic_frames.h"

#include <string>

#include "lib/forest/rng.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"

namespace depthcap::app {

size_t ForEachSyntheticTrainingFrame(
    const SyntheticTrainingOptions& options,
    const std::function<void(const DepthFrame& frame, const Mask& mask, const Skeleton& truth)>& visit) {
  size_t visited = 0;
  uint64_t stream = 0;
  for (const std::string& name : MotionNames()) {
    Result<MotionClip> motion = ProceduralMotion(name);
    if (!motion.ok()) continue;
    for (double height : options.heights_mm) {
      BodyShape body = motion->body;
      body.height_mm = height;
      for (int i = 0; i < options.phases; ++i, ++stream) {
        forest::Rng rng(forest::SubSeed(options.seed, stream));
        Placement where;
        where.x_mm = static_cast<double>(rng.Between(-600, 600));
        where.z_mm = static_cast<double>(rng.Between(2200, 3600));
        where.facing_deg = static_cast<double>(rng.Between(-30, 30));
        const auto room_seed = static_cast<uint32_t>(rng.Next());
        const PerformerRenderer renderer(RandomRoom(room_seed, where.x_mm, where.z_mm), 320, 240);
        const double t = motion->duration_s * (i + 0.5) / options.phases;
        const PerformerFrame f =
            renderer.Render(body, SampleMotion(*motion, t), where, FrameSeed(room_seed, static_cast<uint64_t>(i)));
        const Result<Segmentation> person = SegmentPerson(f.frame);
        if (!person.ok()) continue;
        visit(f.frame, person->mask, f.truth);
        ++visited;
      }
    }
  }
  return visited;
}

}  // namespace depthcap::app
