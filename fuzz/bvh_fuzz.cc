// Fuzz target: BVH text through ParseBvh, then forward kinematics of the rest pose and
// the first and last frames, and the conversion into a performer motion.
// Property: a parsed clip holds frame_count * channel_count values.
#include "fuzz/fuzz_input.h"
#include "lib/performer/bvh.h"
#include "lib/performer/bvh_motion.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace depthcap;
  const Result<BvhClip> clip = ParseBvh(fuzz::AsText(data, size), "input.bvh");
  if (!clip.ok()) {
    DEPTHCAP_FUZZ_CHECK(clip.status().message().find("input.bvh") == 0, clip.status().ToString());
    return 0;
  }
  DEPTHCAP_FUZZ_CHECK(clip->values.size() == clip->frame_count * clip->channel_count, "value count");
  (void)BvhRestPositions(*clip);
  if (clip->frame_count > 0) {
    (void)BvhPositions(*clip, 0);
    (void)BvhPositions(*clip, clip->frame_count - 1);
  }
  (void)MotionFromBvh(*clip, BvhImportOptions{});
  return 0;
}
