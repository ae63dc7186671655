// Internal to lib/segment: the steps SegmentPerson (segment.h) and SegmentPeople
// (people.h) share, in the order they run. Each is exactly what SegmentPerson has
// always done; SegmentPeople adds only the choice of several regions and who gets
// which satellite.
// Thread-safety: pure functions.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/segment/components.h"
#include "lib/segment/floor.h"
#include "lib/segment/segment.h"
#include "lib/segment/threshold.h"

namespace depthcap::segment_steps {

// A 1 mm depth histogram's first size (bins, mm): most frames reach a few metres, so a
// few thousand bins to clear, not 65,536.
inline constexpr size_t kFirstHistogramBins = 4096;

// Grows `histogram` (at least doubling) to hold depth `z`.
inline void GrowToHold(std::vector<uint32_t>& histogram, uint16_t z) {
  if (z >= histogram.size()) histogram.resize(std::max<size_t>(size_t{z} + 1, 2 * histogram.size()), 0);
}

// Counts depth `z` into `histogram`, grown to hold it.
inline void CountDepth(std::vector<uint32_t>& histogram, uint16_t z) {
  GrowToHold(histogram, z);
  ++histogram[z];
}

// InvalidArgument when the frame is empty or its sample count is not width x height.
Status CheckFrame(const DepthFrame& frame);

// Steps 1 and 2 of segment.h: the floor, the candidates (non-zero pixels that are
// neither floor nor beyond the far plane), eq. (1)'s threshold on their histogram and
// whether it separates a person from a background.
struct Prepared {
  FloorPlane floor;  // valid when removed
  Mask candidates;
  Region box;  // holding every candidate (only the box is set); empty (min > max) for none
  uint16_t threshold_mm = 0;
  DepthSplit split;
  bool background_split = false;  // the split passes SplitSeparatesBackground
};
Prepared Prepare(const DepthFrame& frame, const SegmenterOptions& o);

// `candidates` with every pixel deeper than threshold_mm cleared (eq. (1)'s near
// class), or with every pixel at most that deep cleared (its far class).
Mask NearClass(const Mask& candidates, const DepthFrame& frame, uint16_t threshold_mm);
Mask FarClass(const Mask& candidates, const DepthFrame& frame, uint16_t threshold_mm);

// A region that passes the hard checks for a person (step 3): its index, its
// one-plane share (PlaneShares) and its FurnitureLikeness (about 0..1, lower = more like a
// person), and whether it is cut by the image's left or right border.
struct Pick {
  int region = -1;         // index into the labels' regions; -1 = none
  double plane_share = 0;  // its one-plane share (PlaneShares)
  double score = 0;        // its FurnitureLikeness
  bool side_cut = false;
};

// Whether region r of `labels` passes the hard checks; fills *pick when it does.
bool PersonLikeRegion(const RegionLabels& labels, size_t r, const DepthFrame& frame, const SegmenterOptions& o,
                      Pick* pick);

// Every person-like region of `labels`, in region order.
std::vector<Pick> PersonLikeRegions(const RegionLabels& labels, const DepthFrame& frame, const SegmenterOptions& o);

// SegmentPerson's choice among `picks`: the least furniture-like not cut by a side
// border, else the least furniture-like cut by one (the first on ties); region -1 when
// `picks` is empty.
Pick PickPerson(const std::vector<Pick>& picks);

// Whether region s may rejoin person p as a satellite (step 4): inside p's bounding
// box grown by satellite_margin_px, at most satellite_max_share of its size, and from
// satellite_nearer_mm in front of to satellite_farther_mm behind its mean depth.
bool IsSatellite(const Region& s, const Region& p, const SegmenterOptions& o);

// Adds to *keep (the person's regions) the regions that touch them from in front
// (hands and forearms held toward the camera): at most satellite_max_share of the
// person's size, at most satellite_max_extent_mm across, and on average from 0 to
// satellite_nearer_mm nearer than the nearest kept pixel within the gap radius.
// Regions set in *taken (someone's already, *keep's included) are never added; those
// added are set in *taken too. Returns whether any region was added.
// `person` is the person's region (or several regions' union: their pixel count and
// bounding box).
bool AddNearContacts(const DepthFrame& frame, const RegionLabels& labels, const Region& person,
                     const SegmenterOptions& o, std::vector<bool>* keep, std::vector<bool>* taken);

// The mask of the regions set in `keep` (person's among them), small holes filled
// (step 4), and its stats.
struct Person {
  Mask mask;
  PersonStats stats;
};
Person MaskAndStats(const DepthFrame& frame, const RegionLabels& labels, int person, const std::vector<bool>& keep,
                    const SegmenterOptions& o);

}  // namespace depthcap::segment_steps
