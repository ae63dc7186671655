#include "lib/segment/segment_steps.h"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

#include "lib/segment/planarity.h"

namespace depthcap::segment_steps {
namespace {

// Non-zero pixels that are neither floor nor beyond the far plane, and their 1 mm
// depth histogram (as DepthHistogram(frame, &mask) gives it), in one pass.
struct CandidatePixels {
  Mask mask;
  std::vector<uint32_t> histogram;
  Region box;  // of the candidates (only the box is set); empty (min > max) for none
};

// out[u] = 1 where 0 < row[u] <= far, else 0 (z - 1 < far: no reading wraps to 65535).
void MarkReadings(const uint16_t* __restrict row, int width, uint16_t far, uint8_t* __restrict out) {
  for (int u = 0; u < width; ++u) out[u] = static_cast<uint16_t>(row[u] - 1) < far;
}

// out[u] = 0 where pixel (u, v) lies within the floor's tolerance above it (or below
// it), for the whole row: a loop the compiler vectorises, computed at every pixel
// (those without a reading are 0 in `out` already).
void ClearFloor(const uint16_t* __restrict row, int v, int width, const Intrinsics& k, const FloorPlane& floor,
                const SegmenterTuning& t, uint8_t* __restrict out) {
  for (int u = 0; u < width; ++u) {
    const uint16_t z = row[u];
    const float zm = static_cast<float>(z) * 0.001f;
    const float tol = static_cast<float>(t.floor_tolerance_mm + t.floor_tolerance_per_m2_mm * zm * zm);
    const Point3 p = Unproject(k, static_cast<float>(u), static_cast<float>(v), z);
    out[u] = static_cast<uint8_t>(out[u] & static_cast<uint8_t>(!(floor.HeightMm(p) < tol)));
  }
}

// The deepest row[u] with out[u] set (out holds 0 or 1), 0 for none; vectorised.
uint16_t DeepestMarked(const uint16_t* __restrict row, const uint8_t* __restrict out, int width) {
  uint16_t deepest = 0;
  for (int u = 0; u < width; ++u) deepest = std::max(deepest, static_cast<uint16_t>(row[u] * out[u]));
  return deepest;
}

// out[i] = in[i] where depth[i] is on the `near` side of the threshold, else 0; a loop
// the compiler vectorises.
void KeepClass(const uint8_t* __restrict in, const uint16_t* __restrict depth, size_t n, uint16_t threshold_mm,
               bool near, uint8_t* __restrict out) {
  for (size_t i = 0; i < n; ++i)
    out[i] = static_cast<uint8_t>(in[i] & static_cast<uint8_t>((depth[i] <= threshold_mm) == near));
}

Mask Class(const Mask& candidates, const DepthFrame& frame, uint16_t threshold_mm, bool near) {
  Mask m(candidates.width, candidates.height);
  KeepClass(candidates.data.data(), frame.depth_mm.data(), m.data.size(), threshold_mm, near, m.data.data());
  return m;
}

CandidatePixels Candidates(const DepthFrame& frame, const SegmenterOptions& o, const FloorPlane& floor) {
  // The histogram grows to each row's deepest candidate before the row is counted.
  CandidatePixels c{Mask(frame.width, frame.height), std::vector<uint32_t>(kFirstHistogramBins, 0), {}};
  c.box.min_u = frame.width, c.box.min_v = frame.height, c.box.max_u = -1, c.box.max_v = -1;
  uint16_t deepest = 0;
  const uint16_t far = o.far_plane_mm > 0 ? o.far_plane_mm : uint16_t{65535};
  for (int v = 0; v < frame.height; ++v) {
    const uint16_t* row = &frame.depth_mm[frame.index(0, v)];
    uint8_t* out = &c.mask.data[c.mask.index(0, v)];
    // Readings up to the far plane, less the floor (loops the compiler vectorises),
    // then the histogram over the candidates' runs.
    MarkReadings(row, frame.width, far, out);
    if (floor.valid) ClearFloor(row, v, frame.width, frame.intrinsics, floor, o.tuning, out);
    const uint16_t row_deepest = DeepestMarked(row, out, frame.width);
    if (row_deepest == 0) continue;        // no candidate in the row
    GrowToHold(c.histogram, row_deepest);  // once for the row
    deepest = std::max(deepest, row_deepest);
    int u = NextSetInRow(out, 0, frame.width);
    c.box.min_u = std::min(c.box.min_u, u);
    c.box.min_v = std::min(c.box.min_v, v), c.box.max_v = v;
    for (; u < frame.width; u = NextSetInRow(out, u, frame.width)) {
      for (; u < frame.width && out[u]; ++u) ++c.histogram[row[u]];
      c.box.max_u = std::max(c.box.max_u, u - 1);  // the run's last pixel
    }
  }
  c.histogram.resize(static_cast<size_t>(deepest) + 1);
  return c;
}

bool SplitSeparatesBackground(const DepthSplit& s, const SegmenterOptions& o) {
  return s.near_count >= o.min_person_pixels && s.far_count > 0 &&
         s.far_mean_mm - s.near_mean_mm >= o.tuning.min_class_separation_mm &&
         s.valley_ratio <= o.tuning.max_valley_ratio;
}

double RegionHeightMm(const Region& r, const Intrinsics& k) {
  return static_cast<double>(r.max_v - r.min_v + 1) * r.MeanDepthMm() / k.fy;
}

// Share of its bounding box a region covers (a person's limbs and head leave much
// of it empty; the front of a box or cabinet does not).
double BoxFill(const Region& r) {
  const double area = static_cast<double>(r.max_u - r.min_u + 1) * static_cast<double>(r.max_v - r.min_v + 1);
  return static_cast<double>(r.pixel_count) / area;
}

// How much a region looks like furniture (about 0..1; lower = more like a person):
// the largest of its box fill, its one-plane share and its two-plane share less
// second_plane_allowance_. People leave much of their bounding box empty and no one
// or two planes explain them; boxes, cabinets and doors (a front and a side or top
// face, or two boxes side by side) fail at least one of these.
double FurnitureLikeness(const Region& reg, const std::vector<double>& shares, const SegmenterOptions& o) {
  double f = std::max(BoxFill(reg), shares[0]);
  if (shares.size() > 1) f = std::max(f, shares[1] - o.tuning.second_plane_allowance);
  return f;
}

// Whether region r passes the hard checks for a person; fills *pick when it does.
bool PersonLike(const Region& reg, const RegionLabels& labels, size_t r, const DepthFrame& frame,
                const SegmenterOptions& o, Pick* pick) {
  if (reg.pixel_count < o.min_person_pixels) return false;
  if (RegionHeightMm(reg, frame.intrinsics) < o.min_person_height_mm) return false;
  if (BoxFill(reg) > o.tuning.max_box_fill) return false;            // a rectangle: furniture
  if (reg.min_u == 0 && reg.max_u == frame.width - 1) return false;  // wall to wall
  const std::vector<double> shares = PlaneShares(frame, labels, r, o.tuning.planarity);
  if (shares[0] > o.tuning.max_plane_share && BoxFill(reg) >= o.tuning.flat_face_min_fill) return false;  // a flat face
  *pick = {static_cast<int>(r), shares[0], FurnitureLikeness(reg, shares, o),
           reg.min_u == 0 || reg.max_u == frame.width - 1};
  return true;
}

// Where each region meets the kept regions: pixels with a kept pixel within the
// gap radius, and the mean depth step (kept depth - own depth, mm; > 0 = in front).
struct Contact {
  size_t pixels = 0;
  double step_sum_mm = 0;
};

// The lower median of `depths` (the smallest depth that at least half of them do not
// exceed); 0 for none. Reorders `depths`.
uint16_t LowerMedian(std::vector<uint16_t>* depths) {
  if (depths->empty()) return 0;
  const auto at = depths->begin() + static_cast<long>((depths->size() - 1) / 2);
  std::nth_element(depths->begin(), at, depths->end());
  return *at;
}

PersonStats ComputeStats(const DepthFrame& frame, const Mask& mask, const Region& r) {
  PersonStats s;
  s.min_u = r.min_u, s.min_v = r.min_v, s.max_u = r.max_u, s.max_v = r.max_v;
  int64_t su = 0, sv = 0;  // pixel sums: exact, as doubles summing integers were
  double sx = 0, sy = 0, sz = 0;
  std::vector<uint16_t> depths;  // the person's, for the median (the mask is 0 outside r)
  depths.reserve(static_cast<size_t>(r.pixel_count));
  for (int v = r.min_v; v <= r.max_v; ++v) {
    const uint8_t* row = &mask.data[mask.index(0, v)];
    for (int u = NextSetInRow(row, r.min_u, r.max_u + 1); u <= r.max_u; u = NextSetInRow(row, u, r.max_u + 1)) {
      for (; u <= r.max_u && row[u]; ++u) {
        ++s.pixel_count;
        su += u, sv += v;
        const uint16_t z = frame.at(u, v);
        if (z == 0) continue;
        const Point3 p = Unproject(frame.intrinsics, static_cast<float>(u), static_cast<float>(v), z);
        sx += p.x, sy += p.y, sz += p.z;
        depths.push_back(z);
      }
    }
  }
  const size_t with_depth = depths.size();
  const double n = static_cast<double>(s.pixel_count);
  s.centroid_px = {static_cast<float>(static_cast<double>(su) / n), static_cast<float>(static_cast<double>(sv) / n)};
  const double nd = static_cast<double>(std::max<size_t>(with_depth, 1));
  s.centroid_mm = {static_cast<float>(sx / nd), static_cast<float>(sy / nd), static_cast<float>(sz / nd)};
  s.median_depth_mm = LowerMedian(&depths);
  return s;
}

}  // namespace

Status CheckFrame(const DepthFrame& frame) {
  if (frame.empty() || frame.depth_mm.size() != static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height))
    return Status::InvalidArgument("depth frame " + std::to_string(frame.frame_number) + ": " +
                                   std::to_string(frame.width) + "x" + std::to_string(frame.height) + " with " +
                                   std::to_string(frame.depth_mm.size()) + " samples");
  return Status::Ok();
}

Prepared Prepare(const DepthFrame& frame, const SegmenterOptions& o) {
  Prepared p;
  if (o.remove_floor) p.floor = o.known_floor.valid ? o.known_floor : FindFloorPlane(frame, o.tuning.floor_search);
  CandidatePixels found = Candidates(frame, o, p.floor);
  p.candidates = std::move(found.mask);
  p.box = found.box;
  p.threshold_mm = IterativeThreshold(found.histogram, o.tuning.threshold_tolerance_mm);
  p.split = AnalyzeSplit(found.histogram, p.threshold_mm, o.tuning.valley_half_width_mm);
  p.background_split = SplitSeparatesBackground(p.split, o);
  return p;
}

Mask NearClass(const Mask& candidates, const DepthFrame& frame, uint16_t threshold_mm) {
  return Class(candidates, frame, threshold_mm, true);
}

Mask FarClass(const Mask& candidates, const DepthFrame& frame, uint16_t threshold_mm) {
  return Class(candidates, frame, threshold_mm, false);
}

bool PersonLikeRegion(const RegionLabels& labels, size_t r, const DepthFrame& frame, const SegmenterOptions& o,
                      Pick* pick) {
  return PersonLike(labels.regions[r], labels, r, frame, o, pick);
}

std::vector<Pick> PersonLikeRegions(const RegionLabels& labels, const DepthFrame& frame, const SegmenterOptions& o) {
  std::vector<Pick> picks;
  for (size_t r = 0; r < labels.regions.size(); ++r) {
    Pick pick;
    if (PersonLike(labels.regions[r], labels, r, frame, o, &pick)) picks.push_back(pick);
  }
  return picks;
}

Pick PickPerson(const std::vector<Pick>& picks) {
  Pick best[2];  // [0] inside the image, [1] cut by a side border
  for (const Pick& pick : picks) {
    Pick& b = best[pick.side_cut ? 1 : 0];
    if (b.region >= 0 && pick.score >= b.score) continue;
    b = pick;
  }
  return best[0].region >= 0 ? best[0] : best[1];
}

bool IsSatellite(const Region& s, const Region& p, const SegmenterOptions& o) {
  if (static_cast<double>(s.pixel_count) > o.tuning.satellite_max_share * static_cast<double>(p.pixel_count))
    return false;
  const int m = o.tuning.satellite_margin_px;
  if (s.min_u < p.min_u - m || s.max_u > p.max_u + m || s.min_v < p.min_v - m || s.max_v > p.max_v + m) return false;
  const double z = p.MeanDepthMm(), sz = s.MeanDepthMm();
  return sz >= z - o.tuning.satellite_nearer_mm && sz <= z + o.tuning.satellite_farther_mm;
}

bool AddNearContacts(const DepthFrame& frame, const RegionLabels& labels, const Region& p, const SegmenterOptions& o,
                     std::vector<bool>* keep, std::vector<bool>* taken) {
  const int gap = static_cast<int>(o.tuning.satellite_gap_fraction * frame.width + 0.5);
  if (gap <= 0) return false;
  const int u0 = std::max(0, p.min_u - gap), v0 = std::max(0, p.min_v - gap);
  const int u1 = std::min(frame.width - 1, p.max_u + gap), v1 = std::min(frame.height - 1, p.max_v + gap);
  // Nearest kept depth within the gap radius (a min filter; 65535 = none).
  const std::vector<uint8_t> kept(keep->begin(), keep->end()), blocked(taken->begin(), taken->end());  // bytes
  // Labelled pixels lie in the labels' box: outside it, nothing is kept or in contact.
  const int lu0 = std::max(u0, labels.min_u), lu1 = std::min(u1, labels.max_u);
  const int lv0 = std::max(v0, labels.min_v), lv1 = std::min(v1, labels.max_v);
  cv::Mat nearest(v1 - v0 + 1, u1 - u0 + 1, CV_16U, cv::Scalar(65535));
  for (int v = lv0; v <= lv1; ++v) {
    const int32_t* label = &labels.label[labels.index(lu0, v)];  // label[u - lu0]: pixel u
    const uint16_t* depth = &frame.depth_mm[frame.index(0, v)];
    uint16_t* out = nearest.ptr<uint16_t>(v - v0);
    for (int u = lu0; u <= lu1; ++u) {
      const int32_t l = label[u - lu0];
      const bool is_kept = l >= 0 && kept[static_cast<size_t>(l)];
      out[u - u0] = is_kept && depth[u] ? depth[u] : uint16_t{65535};
    }
  }
  cv::erode(nearest, nearest, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * gap + 1, 2 * gap + 1)));
  std::vector<Contact> contact(labels.regions.size());
  for (int v = lv0; v <= lv1; ++v) {
    const int32_t* label = &labels.label[labels.index(lu0, v)];
    const uint16_t* depth = &frame.depth_mm[frame.index(0, v)];
    const uint16_t* in = nearest.ptr<uint16_t>(v - v0);
    for (int u = lu0; u <= lu1; ++u) {
      const int32_t l = label[u - lu0];
      const uint16_t near = in[u - u0];
      if (l < 0 || near == 65535 || blocked[static_cast<size_t>(l)]) continue;
      Contact& c = contact[static_cast<size_t>(l)];
      ++c.pixels;
      c.step_sum_mm += static_cast<double>(near) - static_cast<double>(depth[u]);
    }
  }
  const double max_pixels = o.tuning.satellite_max_share * static_cast<double>(p.pixel_count);
  bool added = false;
  for (size_t r = 0; r < labels.regions.size(); ++r) {
    const Region& s = labels.regions[r];
    const Contact& c = contact[r];
    if ((*taken)[r] || c.pixels == 0 || static_cast<double>(s.pixel_count) > max_pixels) continue;
    const double extent_px = std::max(s.max_u - s.min_u + 1, s.max_v - s.min_v + 1);
    if (extent_px * s.MeanDepthMm() / frame.intrinsics.fx > o.tuning.satellite_max_extent_mm) continue;
    const double step = c.step_sum_mm / static_cast<double>(c.pixels);
    if (!(step > 0 && step <= o.tuning.satellite_nearer_mm)) continue;
    (*keep)[r] = true;
    (*taken)[r] = true;
    added = true;
  }
  return added;
}

Person MaskAndStats(const DepthFrame& frame, const RegionLabels& labels, int person, const std::vector<bool>& keep,
                    const SegmenterOptions& o) {
  Person out{Mask(frame.width, frame.height), {}};
  // The kept regions' pixels lie in the union of their bounding boxes, which is the
  // bounding box of those pixels.
  Region r = labels.regions[static_cast<size_t>(person)];
  for (size_t k = 0; k < keep.size(); ++k) {
    if (!keep[k]) continue;
    const Region& kept = labels.regions[k];
    r.min_u = std::min(r.min_u, kept.min_u), r.max_u = std::max(r.max_u, kept.max_u);
    r.min_v = std::min(r.min_v, kept.min_v), r.max_v = std::max(r.max_v, kept.max_v);
  }
  const std::vector<uint8_t> kept(keep.begin(), keep.end());  // a byte per region, cheaper to read than bits
  for (int v = r.min_v; v <= r.max_v; ++v) {
    const int32_t* label = &labels.label[labels.index(r.min_u, v)];  // label[u - r.min_u]: pixel u
    uint8_t* row = &out.mask.data[out.mask.index(r.min_u, v)];
    for (int u = 0; u <= r.max_u - r.min_u; ++u) row[u] = label[u] >= 0 && kept[static_cast<size_t>(label[u])];
  }
  const size_t max_hole = static_cast<size_t>(o.tuning.max_hole_fraction * static_cast<double>(out.mask.data.size()));
  FillSmallHoles(out.mask, r.min_u, r.min_v, r.max_u, r.max_v, max_hole);
  out.stats = ComputeStats(frame, out.mask, r);
  return out;
}

}  // namespace depthcap::segment_steps
