#include "lib/segment/segment.h"

#include <algorithm>
#include <string>

#include "lib/segment/segment_steps.h"

namespace depthcap {
std::vector<uint32_t> DepthHistogram(const DepthFrame& frame, const Mask* keep) {
  // One pass, the bins growing to the deepest depth seen.
  std::vector<uint32_t> h(segment_steps::kFirstHistogramBins, 0);
  uint16_t deepest = 0;
  const size_t n = frame.depth_mm.size();
  for (size_t i = 0; i < n; ++i) {
    const uint16_t z = frame.depth_mm[i];
    if (keep != nullptr && !keep->data[i]) continue;
    segment_steps::CountDepth(h, z);
    deepest = std::max(deepest, z);
  }
  h.resize(static_cast<size_t>(deepest) + 1);
  h[0] = 0;
  return h;
}

Mask BareThresholdMask(const DepthFrame& frame) {
  Mask m(frame.width, frame.height);
  const uint16_t t = IterativeThreshold(DepthHistogram(frame));
  for (size_t i = 0; i < m.data.size(); ++i) {
    const uint16_t z = frame.depth_mm[i];
    m.data[i] = z != 0 && z <= t;
  }
  return m;
}

Result<Segmentation> SegmentPerson(const DepthFrame& frame, const SegmenterOptions& o) {
  using namespace segment_steps;
  if (Status bad = CheckFrame(frame); !bad.ok()) return bad;
  Segmentation seg;
  Prepared prep = Prepare(frame, o);
  seg.floor = prep.floor;
  seg.floor_removed = seg.floor.valid;
  seg.threshold_mm = prep.threshold_mm;
  seg.split = prep.split;
  seg.background_split = prep.background_split;
  RegionLabels labels;
  Pick pick;
  if (seg.background_split) {  // the near class first; furniture may be nearer still
    labels =
        LabelDepthRegions(frame, NearClass(prep.candidates, frame, seg.threshold_mm), o.tuning.continuity, prep.box);
    pick = PickPerson(PersonLikeRegions(labels, frame, o));
    seg.background_split = pick.region >= 0;
  }
  if (pick.region < 0) {
    labels = LabelDepthRegions(frame, prep.candidates, o.tuning.continuity, prep.box);
    pick = PickPerson(PersonLikeRegions(labels, frame, o));
  }
  const int person = pick.region;
  seg.plane_share = pick.plane_share;
  if (person < 0)
    return Status::NotFound("depth frame " + std::to_string(frame.frame_number) +
                            ": no person-sized region (at least " + std::to_string(o.min_person_pixels) +
                            " pixels and " + std::to_string(static_cast<int>(o.min_person_height_mm)) + " mm tall)");
  std::vector<bool> keep(labels.regions.size(), false);
  keep[static_cast<size_t>(person)] = true;
  const Region& p = labels.regions[static_cast<size_t>(person)];
  for (size_t r = 0; r < labels.regions.size(); ++r)
    if (static_cast<int>(r) != person && IsSatellite(labels.regions[r], p, o)) keep[r] = true;
  // A hand may touch only a forearm piece that itself rejoins: a few rounds.
  std::vector<bool> taken = keep;
  for (int round = 0; round < o.tuning.satellite_rounds && AddNearContacts(frame, labels, p, o, &keep, &taken);
       ++round) {
  }
  Person found = MaskAndStats(frame, labels, person, keep, o);
  seg.mask = std::move(found.mask);
  seg.stats = found.stats;
  return seg;
}

}  // namespace depthcap
