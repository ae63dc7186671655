// SegmentPerson on the synthetic performer: every built-in motion, rendered into a
// generated room with the sensor model, is found in every frame, close to the exact
// mask. (A person facing the camera with arms spread is nearly one plane; the flat-face
// rule must not take them for furniture.)
#include <catch2/catch.hpp>

#include <cstdio>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"

using namespace depthcap;

TEST_CASE("SegmentPerson finds the synthetic performer in every frame of every built-in motion",
          "[segment][performer]") {
  const Placement where;  // the renderer's default spot
  PerformerRenderer renderer(RandomRoom(1, where.x_mm, where.z_mm), 320, 240);
  for (const std::string& name : MotionNames()) {
    const Result<MotionClip> clip = ProceduralMotion(name);
    REQUIRE(clip.ok());
    int found = 0, frames = 0;
    double iou_sum = 0;
    for (double t = 0; t < clip->duration_s; t += 0.2, ++frames) {
      const PerformerFrame f =
          renderer.Render(clip->body, SampleMotion(*clip, t), where, 7 + static_cast<uint32_t>(frames));
      const Result<Segmentation> s = SegmentPerson(f.frame);
      if (!s.ok()) continue;
      ++found;
      iou_sum += MaskIoU(s->mask, f.mask);
    }
    INFO(name << ": found in " << found << " of " << frames << " frames");
    CHECK(found == frames);
    if (found > 0) CHECK(iou_sum / found > 0.9);
  }
}
