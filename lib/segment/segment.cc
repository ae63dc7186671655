#include "lib/segment/segment.h"

#include <algorithm>
#include <string>

namespace depthcap {
namespace {

// Non-zero pixels that are neither floor nor beyond the far plane.
Mask Candidates(const DepthFrame& frame, const SegmenterOptions& o, const FloorPlane& floor) {
  Mask m(frame.width, frame.height);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const uint16_t z = frame.at(u, v);
      if (z == 0 || (o.far_plane_mm > 0 && z > o.far_plane_mm)) continue;
      if (floor.valid) {
        const float zm = static_cast<float>(z) * 0.001f;
        const float tol = static_cast<float>(o.floor_tolerance_mm + o.floor_tolerance_per_m2_mm * zm * zm);
        const Point3 p = Unproject(frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z);
        if (floor.HeightMm(p) < tol) continue;
      }
      m.at(u, v) = 1;
    }
  }
  return m;
}

bool SplitSeparatesBackground(const DepthSplit& s, const SegmenterOptions& o) {
  return s.near_count >= o.min_person_pixels && s.far_count > 0 &&
         s.far_mean_mm - s.near_mean_mm >= o.min_class_separation_mm &&
         s.valley_ratio <= o.max_valley_ratio;
}

void KeepNear(Mask& m, const DepthFrame& frame, uint16_t threshold_mm) {
  for (size_t i = 0; i < m.data.size(); ++i)
    if (frame.depth_mm[i] > threshold_mm) m.data[i] = 0;
}

double RegionHeightMm(const Region& r, const Intrinsics& k) {
  return static_cast<double>(r.max_v - r.min_v + 1) * r.MeanDepthMm() / k.fy;
}

// Index of the largest person-sized region, or -1.
int PickPerson(const RegionLabels& labels, const DepthFrame& frame, const SegmenterOptions& o) {
  int best = -1;
  size_t best_count = 0;
  for (size_t r = 0; r < labels.regions.size(); ++r) {
    const Region& reg = labels.regions[r];
    if (reg.pixel_count < o.min_person_pixels || reg.pixel_count <= best_count) continue;
    if (RegionHeightMm(reg, frame.intrinsics) < o.min_person_height_mm) continue;
    best = static_cast<int>(r);
    best_count = reg.pixel_count;
  }
  return best;
}

uint16_t MedianDepth(const DepthFrame& frame, const Mask& mask) {
  std::vector<uint32_t> h = DepthHistogram(frame, &mask);
  uint64_t total = 0;
  for (size_t i = 1; i < h.size(); ++i) total += h[i];
  uint64_t seen = 0;
  for (size_t i = 1; i < h.size(); ++i) {
    seen += h[i];
    if (2 * seen >= total) return static_cast<uint16_t>(i);
  }
  return 0;
}

PersonStats ComputeStats(const DepthFrame& frame, const Mask& mask, const Region& r) {
  PersonStats s;
  s.min_u = r.min_u, s.min_v = r.min_v, s.max_u = r.max_u, s.max_v = r.max_v;
  double su = 0, sv = 0, sx = 0, sy = 0, sz = 0;
  size_t with_depth = 0;
  for (int v = r.min_v; v <= r.max_v; ++v) {
    for (int u = r.min_u; u <= r.max_u; ++u) {
      if (!mask.at(u, v)) continue;
      ++s.pixel_count;
      su += u, sv += v;
      const uint16_t z = frame.at(u, v);
      if (z == 0) continue;
      const Point3 p = Unproject(frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z);
      sx += p.x, sy += p.y, sz += p.z;
      ++with_depth;
    }
  }
  const double n = static_cast<double>(s.pixel_count);
  s.centroid_px = {static_cast<float>(su / n), static_cast<float>(sv / n)};
  const double nd = static_cast<double>(std::max<size_t>(with_depth, 1));
  s.centroid_mm = {static_cast<float>(sx / nd), static_cast<float>(sy / nd), static_cast<float>(sz / nd)};
  s.median_depth_mm = MedianDepth(frame, mask);
  return s;
}

}  // namespace

std::vector<uint32_t> DepthHistogram(const DepthFrame& frame, const Mask* keep) {
  uint16_t deepest = 0;
  for (size_t i = 0; i < frame.depth_mm.size(); ++i)
    if (!keep || keep->data[i]) deepest = std::max(deepest, frame.depth_mm[i]);
  std::vector<uint32_t> h(static_cast<size_t>(deepest) + 1, 0);
  for (size_t i = 0; i < frame.depth_mm.size(); ++i)
    if (!keep || keep->data[i]) ++h[frame.depth_mm[i]];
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
  if (frame.empty() || frame.depth_mm.size() != static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height))
    return Status::InvalidArgument("depth frame " + std::to_string(frame.frame_number) + ": " +
                                   std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                   " with " + std::to_string(frame.depth_mm.size()) + " samples");
  Segmentation seg;
  if (o.remove_floor) seg.floor = o.known_floor.valid ? o.known_floor : FindFloorPlane(frame, o.floor_search);
  seg.floor_removed = seg.floor.valid;
  Mask candidates = Candidates(frame, o, seg.floor);
  const std::vector<uint32_t> hist = DepthHistogram(frame, &candidates);
  seg.threshold_mm = IterativeThreshold(hist, o.threshold_tolerance_mm);
  seg.split = AnalyzeSplit(hist, seg.threshold_mm, o.valley_half_width_mm);
  seg.background_split = SplitSeparatesBackground(seg.split, o);
  if (seg.background_split) KeepNear(candidates, frame, seg.threshold_mm);
  const RegionLabels labels = LabelDepthRegions(frame, candidates, o.continuity);
  const int person = PickPerson(labels, frame, o);
  if (person < 0)
    return Status::NotFound("depth frame " + std::to_string(frame.frame_number) +
                            ": no person-sized region (at least " + std::to_string(o.min_person_pixels) +
                            " pixels and " + std::to_string(static_cast<int>(o.min_person_height_mm)) + " mm tall)");
  seg.mask = Mask(frame.width, frame.height);
  for (size_t i = 0; i < labels.label.size(); ++i) seg.mask.data[i] = labels.label[i] == person;
  const Region& r = labels.regions[static_cast<size_t>(person)];
  const size_t max_hole = static_cast<size_t>(o.max_hole_fraction * static_cast<double>(seg.mask.data.size()));
  FillSmallHoles(seg.mask, r.min_u, r.min_v, r.max_u, r.max_v, max_hole);
  seg.stats = ComputeStats(frame, seg.mask, r);
  return seg;
}

}  // namespace depthcap
