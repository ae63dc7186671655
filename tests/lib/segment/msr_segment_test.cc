// SegmentPerson on real MSR Action3D frames: as they are (only the person is non-zero)
// and composited into generated rooms. Frames are drawn deterministically: 20
// sequences spread over the sorted list (all actions and subjects s01..s08), 6 frames
// each, evenly spaced inside the sequence.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>

#include "lib/io/msr_action3d.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"
#include "tests/support/box_person.h"
#include "tests/support/shared_data.h"

namespace depthcap {
namespace {

constexpr size_t kSequences = 20;
constexpr size_t kFramesPerSequence = 6;

std::vector<DepthFrame> SampleFrames() {
  const std::string dir = testing::SharedDataOrSkip("msr-action3d/depth");
  const Result<std::vector<MsrSequence>> list = ListMsrSequences(dir + "/..");
  REQUIRE(list.ok());
  std::vector<DepthFrame> frames;
  const size_t n = list->size();
  for (size_t s = 0; s < kSequences; ++s) {
    const MsrSequence& seq = (*list)[(s * n) / kSequences + (s * 7) % std::max<size_t>(1, n / kSequences)];
    Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
    REQUIRE(depth.ok());
    const size_t t = depth->frames.size();
    for (size_t f = 0; f < kFramesPerSequence; ++f)
      frames.push_back(std::move(depth->frames[t * (2 * f + 1) / (2 * kFramesPerSequence)]));
  }
  return frames;
}

struct IoUSummary {
  double mean = 0, min = 1;
  void Add(double iou, size_t count) {
    mean += iou / static_cast<double>(count);
    min = std::min(min, iou);
  }
};

TEST_CASE("SegmentPerson on real MSR frames, as they are and in generated rooms", "[segment][msr]") {
  const std::vector<DepthFrame> frames = SampleFrames();
  REQUIRE(frames.size() >= 100);
  IoUSummary as_is, composited, bare;
  size_t split_as_is = 0, split_composited = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Mask truth = testing::NonZero(frames[i]);
    const Result<Segmentation> alone = SegmentPerson(frames[i]);
    as_is.Add(alone.ok() ? MaskIoU(alone->mask, truth) : 0.0, frames.size());
    split_as_is += alone.ok() && alone->background_split;
    bare.Add(MaskIoU(BareThresholdMask(frames[i]), truth), frames.size());

    const Composite scene = CompositePerson(frames[i], static_cast<uint32_t>(1000 + i));
    const Result<Segmentation> in_room = SegmentPerson(scene.frame);
    composited.Add(in_room.ok() ? MaskIoU(in_room->mask, scene.truth) : 0.0, frames.size());
    split_composited += in_room.ok() && in_room->background_split;
  }
  std::printf(
      "msr segment over %zu frames: as-is IoU mean %.4f min %.4f (split used %zu) | "
      "composited IoU mean %.4f min %.4f (split used %zu) | bare eq.1 as-is mean %.4f\n",
      frames.size(), as_is.mean, as_is.min, split_as_is, composited.mean, composited.min, split_composited, bare.mean);
  CHECK(as_is.mean >= 0.98);
  CHECK(composited.mean >= 0.95);
  CHECK(bare.mean < as_is.mean);
}

}  // namespace
}  // namespace depthcap
