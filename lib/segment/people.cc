#include "lib/segment/people.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "lib/segment/components.h"
#include "lib/segment/segment_steps.h"

namespace depthcap {
namespace {

using segment_steps::Pick;

double WidthMm(const Region& r, const Intrinsics& k) {
  return static_cast<double>(r.max_u - r.min_u + 1) * r.MeanDepthMm() / k.fx;
}

double HeightMm(int rows, double depth_mm, const Intrinsics& k) { return static_cast<double>(rows) * depth_mm / k.fy; }

// Region stats of label `index` over the box [u0, u1] x [v0, v1].
Region RegionOf(const DepthFrame& frame, const RegionLabels& labels, int32_t index, int u0, int v0, int u1, int v1) {
  Region r;
  r.min_u = u1, r.max_u = u0, r.min_v = v1, r.max_v = v0;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      if (labels.label[labels.index(u, v)] != index) continue;
      ++r.pixel_count;
      r.depth_sum_mm += frame.at(u, v);
      r.min_u = std::min(r.min_u, u), r.max_u = std::max(r.max_u, u);
      r.min_v = std::min(r.min_v, v), r.max_v = std::max(r.max_v, v);
    }
  return r;
}

// Step 2 of people.h: the column after which region r is cut, or -1.
int CutColumn(const DepthFrame& frame, const RegionLabels& labels, size_t r, const SegmenterOptions& o,
              const PeopleTuning& t) {
  const Region& reg = labels.regions[r];
  if (reg.pixel_count < 2 * o.min_person_pixels || WidthMm(reg, frame.intrinsics) < t.split_min_width_mm) return -1;
  const int w = reg.max_u - reg.min_u + 1;
  std::vector<int> occ(static_cast<size_t>(w), 0), top(static_cast<size_t>(w), reg.max_v + 1),
      bottom(static_cast<size_t>(w), reg.min_v - 1);
  for (int v = reg.min_v; v <= reg.max_v; ++v)
    for (int u = reg.min_u; u <= reg.max_u; ++u) {
      if (labels.label[labels.index(u, v)] != static_cast<int32_t>(r)) continue;
      const size_t c = static_cast<size_t>(u - reg.min_u);
      ++occ[c];
      top[c] = std::min(top[c], v), bottom[c] = std::max(bottom[c], v);
    }
  const int highest = *std::max_element(occ.begin(), occ.end());
  // Prefix (from the left) and suffix maxima of occupancy, pixel sums and row spans.
  std::vector<int> left_max(occ.size()), right_max(occ.size()), left_top(occ.size()), left_bottom(occ.size()),
      right_top(occ.size()), right_bottom(occ.size());
  std::vector<size_t> left_sum(occ.size());
  for (size_t c = 0; c < occ.size(); ++c) {
    const bool first = c == 0;
    left_max[c] = std::max(first ? 0 : left_max[c - 1], occ[c]);
    left_sum[c] = (first ? 0 : left_sum[c - 1]) + static_cast<size_t>(occ[c]);
    left_top[c] = std::min(first ? top[c] : left_top[c - 1], top[c]);
    left_bottom[c] = std::max(first ? bottom[c] : left_bottom[c - 1], bottom[c]);
  }
  for (size_t c = occ.size(); c-- > 0;) {
    const bool last = c + 1 == occ.size();
    right_max[c] = std::max(last ? 0 : right_max[c + 1], occ[c]);
    right_top[c] = std::min(last ? top[c] : right_top[c + 1], top[c]);
    right_bottom[c] = std::max(last ? bottom[c] : right_bottom[c + 1], bottom[c]);
  }
  const double z = reg.MeanDepthMm();
  int best = -1;
  double best_ratio = t.split_max_valley_share;
  for (size_t c = 1; c + 1 < occ.size(); ++c) {
    const int lower_peak = std::min(left_max[c - 1], right_max[c + 1]);
    if (lower_peak < t.split_min_peak_share * highest) continue;
    const double ratio = static_cast<double>(occ[c]) / lower_peak;
    if (ratio > best_ratio) continue;
    const size_t left = left_sum[c], right = reg.pixel_count - left;  // column c goes left
    if (left < o.min_person_pixels || right < o.min_person_pixels) continue;
    if (HeightMm(left_bottom[c] - left_top[c] + 1, z, frame.intrinsics) < o.min_person_height_mm ||
        HeightMm(right_bottom[c + 1] - right_top[c + 1] + 1, z, frame.intrinsics) < o.min_person_height_mm)
      continue;
    best = reg.min_u + static_cast<int>(c);
    best_ratio = ratio;
  }
  return best;
}

// Step 2: cuts region r after column c: the pixels right of c get a new region,
// appended.
void Cut(const DepthFrame& frame, RegionLabels* labels, size_t r, int c) {
  const Region whole = labels->regions[r];
  const int32_t added = static_cast<int32_t>(labels->regions.size());
  for (int v = whole.min_v; v <= whole.max_v; ++v)
    for (int u = c + 1; u <= whole.max_u; ++u) {
      int32_t& l = labels->label[labels->index(u, v)];
      if (l == static_cast<int32_t>(r)) l = added;
    }
  labels->regions[r] = RegionOf(frame, *labels, static_cast<int32_t>(r), whole.min_u, whole.min_v, c, whole.max_v);
  labels->regions.push_back(RegionOf(frame, *labels, added, c + 1, whole.min_v, whole.max_u, whole.max_v));
}

// Undoes Cut(frame, labels, r, c) given the region as it was.
void Uncut(RegionLabels* labels, size_t r, const Region& whole) {
  const int32_t added = static_cast<int32_t>(labels->regions.size() - 1);
  for (int v = whole.min_v; v <= whole.max_v; ++v)
    for (int u = whole.min_u; u <= whole.max_u; ++u) {
      int32_t& l = labels->label[labels->index(u, v)];
      if (l == added) l = static_cast<int32_t>(r);
    }
  labels->regions[r] = whole;
  labels->regions.pop_back();
}

// One labelling (all candidates, or one of eq. (1)'s classes) with its people-like
// regions and which regions came from a cut (step 2).
struct Labelled {
  RegionLabels labels;
  std::vector<bool> cut;
  std::vector<Pick> picks;
};

// Step 2 on every person-like region: cut where CutColumn says when both sides are
// person-like too.
void CutWideRegions(const DepthFrame& frame, const SegmenterOptions& o, const PeopleTuning& t, Labelled* l) {
  l->cut.assign(l->labels.regions.size(), false);
  std::vector<Pick> picks;
  for (const Pick& p : l->picks) {
    const size_t r = static_cast<size_t>(p.region);
    const int c = CutColumn(frame, l->labels, r, o, t);
    if (c < 0) {
      picks.push_back(p);
      continue;
    }
    const Region whole = l->labels.regions[r];
    Cut(frame, &l->labels, r, c);
    Pick left, right;
    if (segment_steps::PersonLikeRegion(l->labels, r, frame, o, &left) &&
        segment_steps::PersonLikeRegion(l->labels, l->labels.regions.size() - 1, frame, o, &right)) {
      picks.push_back(left);
      picks.push_back(right);
      l->cut[r] = true;
      l->cut.push_back(true);
    } else {
      Uncut(&l->labels, r, whole);
      picks.push_back(p);
    }
  }
  l->picks = std::move(picks);
}

// Labels `candidates` (every one of them inside `box`) over `box`.
Labelled Label(const DepthFrame& frame, const Mask& candidates, const Region& box, const SegmenterOptions& o,
               const PeopleTuning& t) {
  Labelled l;
  l.labels = LabelDepthRegions(frame, candidates, o.tuning.continuity, box);
  l.picks = segment_steps::PersonLikeRegions(l.labels, frame, o);
  CutWideRegions(frame, o, t, &l);
  return l;
}

// The near class's labelling with the far class's appended (region indices offset).
// REQUIRES: both label the same box.
void Append(Labelled* near, Labelled far) {
  const int32_t offset = static_cast<int32_t>(near->labels.regions.size());
  std::vector<int32_t>& label = near->labels.label;
  for (size_t i = 0; i < label.size(); ++i)
    if (far.labels.label[i] >= 0) label[i] = far.labels.label[i] + offset;
  near->labels.regions.insert(near->labels.regions.end(), far.labels.regions.begin(), far.labels.regions.end());
  near->cut.insert(near->cut.end(), far.cut.begin(), far.cut.end());
  for (Pick p : far.picks) {
    p.region += offset;
    near->picks.push_back(p);
  }
}

Region Union(const Region& a, const Region& b) {
  Region u = a;
  u.pixel_count += b.pixel_count;
  u.depth_sum_mm += b.depth_sum_mm;
  u.min_u = std::min(a.min_u, b.min_u), u.max_u = std::max(a.max_u, b.max_u);
  u.min_v = std::min(a.min_v, b.min_v), u.max_v = std::max(a.max_v, b.max_v);
  return u;
}

// One person being assembled: its main region, the union of its regions, which
// regions are its, and the eq. (1) class it belongs to.
struct Group {
  Pick main;
  Region whole;
  std::vector<bool> keep;
  int pass = 0;
};

// Step 4: whether the box between a and b (a gap of columns over their common rows,
// or of rows over their common columns) is mostly covered by another person (a region
// of `other`, a person nearer than both by merge_occluder_step_mm) or by no depth,
// with that person at least a third of it.
bool HiddenBetween(const DepthFrame& frame, const RegionLabels& labels, const std::vector<bool>& other, const Region& a,
                   const Region& b, const PeopleTuning& t) {
  const int row0 = std::max(a.min_v, b.min_v), row1 = std::min(a.max_v, b.max_v);
  const int col0 = std::max(a.min_u, b.min_u), col1 = std::min(a.max_u, b.max_u);
  int u0, u1, v0, v1;
  if (col0 > col1 && row1 - row0 + 1 >= std::min(a.max_v - a.min_v + 1, b.max_v - b.min_v + 1) / 2) {
    u0 = col1 + 1, u1 = col0 - 1, v0 = row0, v1 = row1;  // side by side: the columns between
  } else if (row0 > row1 && col1 - col0 + 1 >= std::min(a.max_u - a.min_u + 1, b.max_u - b.min_u + 1) / 2) {
    u0 = col0, u1 = col1, v0 = row1 + 1, v1 = row0 - 1;  // one above the other: the rows between
  } else {
    return false;
  }
  const double limit = std::min(a.MeanDepthMm(), b.MeanDepthMm()) - t.merge_occluder_step_mm;
  size_t hidden = 0, by_person = 0, all = 0;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      const uint16_t z = frame.at(u, v);
      const int32_t l = labels.at(u, v);
      const bool person = l >= 0 && other[static_cast<size_t>(l)] && static_cast<double>(z) < limit;
      ++all;
      hidden += z == 0 || person;
      by_person += person;
    }
  return all > 0 && static_cast<double>(hidden) >= t.merge_min_occluded * static_cast<double>(all) &&
         3 * by_person >= all;
}

bool JoinsHidden(const DepthFrame& frame, const RegionLabels& labels, const std::vector<bool>& other,
                 const Region& person, const Region& piece, const SegmenterOptions& o, const PeopleTuning& t) {
  if (piece.pixel_count * 4 < o.min_person_pixels) return false;
  if (std::abs(person.MeanDepthMm() - piece.MeanDepthMm()) > t.merge_max_depth_mm) return false;
  if (WidthMm(Union(person, piece), frame.intrinsics) > t.merge_max_width_mm) return false;
  return HiddenBetween(frame, labels, other, person, piece, t);
}

// A region's area in m^2 at its mean depth (pixels times the area one pixel covers).
double AreaM2(const Region& r, const Intrinsics& k) {
  const double z_m = r.MeanDepthMm() * 0.001;
  return static_cast<double>(r.pixel_count) * z_m * z_m / (k.fx * k.fy);
}

// The share of region r's box width that its top eighth of rows spans (a head: about
// a third; the top of a box or cabinet: all of it).
double TopWidthShare(const RegionLabels& labels, size_t r) {
  const Region& reg = labels.regions[r];
  const int rows = std::max(1, (reg.max_v - reg.min_v + 1) / 8);
  int u0 = reg.max_u, u1 = reg.min_u;
  for (int v = reg.min_v; v < reg.min_v + rows; ++v)
    for (int u = reg.min_u; u <= reg.max_u; ++u)
      if (labels.label[labels.index(u, v)] == static_cast<int32_t>(r)) u0 = std::min(u0, u), u1 = std::max(u1, u);
  return u1 < u0 ? 0 : static_cast<double>(u1 - u0 + 1) / static_cast<double>(reg.max_u - reg.min_u + 1);
}

// Step 3's size checks: whether region r covers min_person_area_m2..max_person_area_m2
// at its mean depth, and whether it is at least min_person_height_mm tall there.
bool PersonArea(const Region& r, const Intrinsics& k, const PeopleTuning& t) {
  const double area = AreaM2(r, k);
  return area >= t.min_person_area_m2 && area <= t.max_person_area_m2;
}
bool PersonHeight(const Region& r, const Intrinsics& k, const PeopleTuning& t) {
  return HeightMm(r.max_v - r.min_v + 1, r.MeanDepthMm(), k) >= t.min_person_height_mm;
}

enum class Likeness { kNot, kDoubtful, kPerson };

// Step 3's checks beyond SegmentPerson's; `primary` (SegmentPerson's choice) needs
// only the area and side-border ones. kDoubtful: refused only by the height or the
// FurnitureLikeness check.
Likeness PersonLikeness(const DepthFrame& frame, const RegionLabels& labels, const Pick& p, bool primary,
                        const PeopleTuning& t) {
  const Region& reg = labels.regions[static_cast<size_t>(p.region)];
  const Intrinsics& k = frame.intrinsics;
  if (!PersonArea(reg, k, t)) return Likeness::kNot;
  if (p.side_cut && TopWidthShare(labels, static_cast<size_t>(p.region)) > t.side_max_top_share) return Likeness::kNot;
  if (!primary && (!PersonHeight(reg, k, t) || p.score > t.max_furniture_likeness)) return Likeness::kDoubtful;
  return Likeness::kPerson;
}

bool BoxesMeet(const Region& a, const Region& b) {
  return a.min_u <= b.max_u && b.min_u <= a.max_u && a.min_v <= b.max_v && b.min_v <= a.max_v;
}

// Whether person `b` may hide part of person `a`: nearer by merge_occluder_step_mm,
// their boxes meeting.
bool Hides(const Region& b, const Region& a, const PeopleTuning& t) {
  return b.MeanDepthMm() < a.MeanDepthMm() - t.merge_occluder_step_mm && BoxesMeet(a, b);
}

// Step 4, second rule: a piece (at least min_person_pixels / 4, at most the person's
// size) whose box meets the partly hidden person's, from satellite_nearer_mm in front
// of to merge_max_depth_mm behind its mean depth, together at most merge_max_width_mm
// wide.
bool JoinsOverlapping(const DepthFrame& frame, const Region& person, const Region& piece, const SegmenterOptions& o,
                      const PeopleTuning& t) {
  if (piece.pixel_count * 4 < o.min_person_pixels || piece.pixel_count > person.pixel_count) return false;
  if (!BoxesMeet(person, piece)) return false;
  const double dz = piece.MeanDepthMm() - person.MeanDepthMm();
  if (dz < -o.tuning.satellite_nearer_mm || dz > t.merge_max_depth_mm) return false;
  return WidthMm(Union(person, piece), frame.intrinsics) <= t.merge_max_width_mm;
}

// SegmentPerson's choice: the region PickPerson takes among the person-like regions
// of `pass` 0 (-1: none).
int PrimaryRegion(const Labelled& l, const std::vector<int>& pass) {
  std::vector<Pick> first_class;
  for (const Pick& p : l.picks)
    if (pass[static_cast<size_t>(p.region)] == 0) first_class.push_back(p);
  return segment_steps::PickPerson(first_class).region;
}

// Step 1's pairs of touching regions across eq. (1)'s threshold `threshold_mm`
// (near-class region, far-class region) with two 8-neighbouring pixels whose depths
// are continuous, each pair once, sorted. Only pixels within the largest continuous
// step of the threshold can be one of a pair: the others are passed over.
std::vector<std::pair<int32_t, int32_t>> ContinuousAcrossThreshold(const DepthFrame& frame, const RegionLabels& labels,
                                                                   const std::vector<int>& pass,
                                                                   const DepthContinuity& c, uint16_t threshold_mm) {
  // A pair's far pixel lies at most S = step(its depth) beyond the threshold, so S is
  // at most the fixed point of S = step(T + S). The step at 2 m beyond bounds it
  // (steps grow with depth and stay under 2 m to 12.7 m), and each S -> step(T + S)
  // from a bound gives a bound nearer the fixed point.
  int band = 65535;
  if (threshold_mm <= 10700)
    for (int k = 0, s = 2000; k < 4; ++k) band = s = ContinuityStepMm(c, static_cast<uint16_t>(threshold_mm + s));
  const int band_min = threshold_mm - band, band_max = threshold_mm + band;
  std::vector<std::pair<int32_t, int32_t>> pairs;
  if (labels.min_u > labels.max_u || labels.min_v > labels.max_v) return pairs;
  const size_t bw = static_cast<size_t>(labels.max_u - labels.min_u + 1), w = static_cast<size_t>(frame.width);
  // A pixel of region a at depth za against its neighbour of region b (-1: none) at zb.
  auto look = [&](int32_t a, uint16_t za, int32_t b, uint16_t zb) {
    if (b == a || b < 0 || pass[static_cast<size_t>(a)] == pass[static_cast<size_t>(b)]) return;
    if ((za > zb ? za - zb : zb - za) > ContinuityStepMm(c, std::max(za, zb))) return;
    pairs.push_back(pass[static_cast<size_t>(a)] == 0 ? std::make_pair(a, b) : std::make_pair(b, a));
  };
  for (int v = labels.min_v; v <= labels.max_v; ++v) {
    const int32_t* label = labels.label.data() + labels.index(labels.min_u, v);
    const uint16_t* depth = frame.depth_mm.data() + static_cast<size_t>(v) * w + static_cast<size_t>(labels.min_u);
    const bool below = v < labels.max_v;  // the next row is in the box
    for (size_t i = 0; i < bw; ++i) {
      const uint16_t z = depth[i];
      if (z < band_min || z > band_max || label[i] < 0) continue;
      if (i + 1 < bw) look(label[i], z, label[i + 1], depth[i + 1]);
      if (!below) continue;
      if (i > 0) look(label[i], z, label[bw + i - 1], depth[w + i - 1]);
      look(label[i], z, label[bw + i], depth[w + i]);
      if (i + 1 < bw) look(label[i], z, label[bw + i + 1], depth[w + i + 1]);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// The chains of `pairs` (near-class region, far-class region) that leave out
// `primary`: each group's regions, sorted, the groups in the order of their smallest.
std::vector<std::vector<int32_t>> ChainedGroups(const std::vector<std::pair<int32_t, int32_t>>& pairs, int primary) {
  std::vector<int32_t> involved;  // the regions named, sorted; union-find by position
  for (const auto& [n, f] : pairs)
    if (n != primary) involved.push_back(n), involved.push_back(f);
  std::sort(involved.begin(), involved.end());
  involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
  const auto at = [&](int32_t r) {
    return static_cast<size_t>(std::lower_bound(involved.begin(), involved.end(), r) - involved.begin());
  };
  std::vector<size_t> root(involved.size());
  for (size_t i = 0; i < root.size(); ++i) root[i] = i;
  const auto find = [&](size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (const auto& [n, f] : pairs) {
    if (n == primary) continue;
    const size_t x = find(at(n)), y = find(at(f));
    root[std::max(x, y)] = std::min(x, y);  // the root is the group's smallest
  }
  std::vector<std::vector<int32_t>> groups;
  std::vector<size_t> group_of(involved.size());
  for (size_t i = 0; i < involved.size(); ++i) {
    const size_t r = find(i);
    if (r == i) group_of[i] = groups.size(), groups.emplace_back();
    groups[group_of[r]].push_back(involved[i]);
  }
  return groups;
}

// Whether the regions `members` (both classes among them) would be refused as one
// person before their pixels are relabelled: too few pixels (PersonLikeRegion's
// check), or not PersonArea and PersonHeight (PersonLikeness's).
bool TooSmallOrLarge(const RegionLabels& labels, const std::vector<int32_t>& members, const Intrinsics& k,
                     const SegmenterOptions& o, const PeopleTuning& t) {
  Region together = labels.regions[static_cast<size_t>(members[0])];
  for (size_t m = 1; m < members.size(); ++m)
    together = Union(together, labels.regions[static_cast<size_t>(members[m])]);
  return together.pixel_count < o.min_person_pixels || !PersonArea(together, k, t) || !PersonHeight(together, k, t);
}

// Joins `members` into the largest near-class one of them when the result is
// person-like and a person by step 3 (then its pick replaces theirs and the others
// are left empty, no pixel); else leaves every label and region as it was.
void JoinIfPerson(const DepthFrame& frame, const SegmenterOptions& o, const PeopleTuning& t,
                  const std::vector<int32_t>& members, const std::vector<int>& pass, Labelled* l) {
  RegionLabels& labels = l->labels;
  int32_t into = -1;
  for (const int32_t r : members) {
    const size_t count = labels.regions[static_cast<size_t>(r)].pixel_count;
    if (pass[static_cast<size_t>(r)] == 0 &&
        (into < 0 || count > labels.regions[static_cast<size_t>(into)].pixel_count))
      into = r;
  }
  std::vector<Region> regions_before;
  for (const int32_t r : members) regions_before.push_back(labels.regions[static_cast<size_t>(r)]);
  std::vector<std::pair<size_t, int32_t>> relabelled;  // (label index, its region before)
  Region& joined = labels.regions[static_cast<size_t>(into)];
  for (const int32_t r : members) {
    if (r == into) continue;
    Region& piece = labels.regions[static_cast<size_t>(r)];
    for (int v = piece.min_v; v <= piece.max_v; ++v)
      for (int u = piece.min_u; u <= piece.max_u; ++u) {
        const size_t i = labels.index(u, v);
        if (labels.label[i] != r) continue;
        labels.label[i] = into;
        relabelled.emplace_back(i, r);
      }
    joined = Union(joined, piece);
    piece = Region{};
  }
  Pick pick;
  if (!segment_steps::PersonLikeRegion(labels, static_cast<size_t>(into), frame, o, &pick) ||
      PersonLikeness(frame, labels, pick, false, t) != Likeness::kPerson) {
    for (const auto& [i, r] : relabelled) labels.label[i] = r;
    for (size_t m = 0; m < members.size(); ++m) labels.regions[static_cast<size_t>(members[m])] = regions_before[m];
    return;
  }
  std::vector<Pick> picks;
  for (const Pick& p : l->picks)
    if (!std::binary_search(members.begin(), members.end(), p.region)) picks.push_back(p);
  picks.push_back(pick);
  l->picks = std::move(picks);
}

// Step 1, a person cut by eq. (1)'s threshold: regions of both classes that touch
// with continuous depth, chained, SegmentPerson's choice (`primary`) left out, become
// one region when together they are a person (JoinIfPerson).
void JoinAcrossThreshold(const DepthFrame& frame, const SegmenterOptions& o, const PeopleTuning& t, int primary,
                         const std::vector<int>& pass, uint16_t threshold_mm, Labelled* l) {
  const std::vector<std::pair<int32_t, int32_t>> pairs =
      ContinuousAcrossThreshold(frame, l->labels, pass, o.tuning.continuity, threshold_mm);
  for (const std::vector<int32_t>& members : ChainedGroups(pairs, primary))
    if (!TooSmallOrLarge(l->labels, members, frame.intrinsics, o, t)) JoinIfPerson(frame, o, t, members, pass, l);
}

// Step 3: the people among the person-like regions, largest first (`primary`,
// SegmentPerson's choice, needs fewer checks); the doubtful ones into *doubtful.
std::vector<Group> People(const DepthFrame& frame, const Labelled& l, const std::vector<int>& pass, int primary,
                          const PeopleTuning& t, std::vector<Pick>* doubtful) {
  std::vector<Pick> chosen;
  for (const Pick& p : l.picks) {
    const Likeness like = PersonLikeness(frame, l.labels, p, p.region == primary, t);
    if (like == Likeness::kPerson) chosen.push_back(p);
    if (like == Likeness::kDoubtful) doubtful->push_back(p);
  }
  const auto size = [&](const Pick& p) { return l.labels.regions[static_cast<size_t>(p.region)].pixel_count; };
  std::stable_sort(chosen.begin(), chosen.end(), [&](const Pick& a, const Pick& b) { return size(a) > size(b); });
  std::vector<Group> people;
  for (const Pick& p : chosen) {
    Group g{p, l.labels.regions[static_cast<size_t>(p.region)], std::vector<bool>(l.labels.regions.size(), false),
            pass[static_cast<size_t>(p.region)]};
    g.keep[static_cast<size_t>(p.region)] = true;
    people.push_back(std::move(g));
  }
  return people;
}

double CentreDistanceMm(const Region& a, const Region& b, const Intrinsics& k) {
  const double du = 0.5 * (a.min_u + a.max_u - b.min_u - b.max_u), dv = 0.5 * (a.min_v + a.max_v - b.min_v - b.max_v);
  return std::hypot(du / k.fx, dv / k.fy) * a.MeanDepthMm();
}

// Steps 3 (leftover person-like satellites), 4 and 5: gives regions to people.
void Assemble(const DepthFrame& frame, const RegionLabels& labels, const std::vector<int>& pass,
              const SegmenterOptions& o, const PeopleTuning& t, std::vector<Group>* people) {
  std::vector<bool> taken(labels.regions.size(), false);
  std::vector<Group> kept;
  for (Group& g : *people) {  // largest first
    bool satellite = false;
    for (const Group& k : kept)
      satellite = satellite || (g.pass <= k.pass && segment_steps::IsSatellite(g.whole, k.whole, o));
    if (satellite) continue;
    kept.push_back(std::move(g));
  }
  // People found in two pieces behind a nearer one: the smaller joins the larger.
  std::vector<bool> joined(kept.size(), false);
  for (size_t a = 0; a < kept.size(); ++a) {
    for (size_t b = a + 1; b < kept.size(); ++b) {
      if (joined[a] || joined[b] || kept[b].pass > kept[a].pass || Hides(kept[b].whole, kept[a].whole, t)) continue;
      bool hidden = false;
      for (size_t c = 0; c < kept.size(); ++c)
        hidden = hidden || (c != b && !joined[c] && Hides(kept[c].whole, kept[a].whole, t));
      if (!hidden || !JoinsOverlapping(frame, kept[a].whole, kept[b].whole, o, t)) continue;
      for (size_t r = 0; r < labels.regions.size(); ++r) kept[a].keep[r] = kept[a].keep[r] || kept[b].keep[r];
      kept[a].whole = Union(kept[a].whole, kept[b].whole);
      joined[b] = true;
    }
  }
  std::vector<Group> people_left;
  for (size_t a = 0; a < kept.size(); ++a)
    if (!joined[a]) people_left.push_back(std::move(kept[a]));
  kept = std::move(people_left);
  for (const Group& g : kept)
    for (size_t r = 0; r < labels.regions.size(); ++r)
      if (g.keep[r]) taken[r] = true;
  // Pieces of people hidden in part by nearer ones.
  for (Group& g : kept) {
    std::vector<bool> other(labels.regions.size(), false);  // the other people's main regions
    for (const Group& k : kept)
      if (&k != &g) other[static_cast<size_t>(k.main.region)] = true;
    bool hidden = false;  // by a nearer person whose box meets this one's
    for (const Group& k : kept) hidden = hidden || (&k != &g && Hides(k.whole, g.whole, t));
    for (size_t r = 0; r < labels.regions.size(); ++r) {
      if (taken[r] || pass[r] > g.pass) continue;
      const Region& piece = labels.regions[r];
      if (!JoinsHidden(frame, labels, other, g.whole, piece, o, t) &&
          !(hidden && JoinsOverlapping(frame, g.whole, piece, o, t)))
        continue;
      g.keep[r] = true;
      taken[r] = true;
      g.whole = Union(g.whole, piece);
    }
  }
  // Satellites: to the nearest person they qualify for.
  for (size_t r = 0; r < labels.regions.size(); ++r) {
    if (taken[r]) continue;
    Group* best = nullptr;
    double best_mm = 0;
    for (Group& g : kept) {
      const Region& s = labels.regions[r];
      if (pass[r] > g.pass || !segment_steps::IsSatellite(s, g.whole, o)) continue;
      const double mm =
          std::abs(s.MeanDepthMm() - g.whole.MeanDepthMm()) + CentreDistanceMm(s, g.whole, frame.intrinsics);
      if (best == nullptr || mm < best_mm) best = &g, best_mm = mm;
    }
    if (best != nullptr) best->keep[r] = true;
  }
  for (const Group& g : kept)
    for (size_t r = 0; r < labels.regions.size(); ++r)
      if (g.keep[r]) taken[r] = true;
  // Near contacts, nearest person first, a few rounds; only the person's own class.
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Group& a, const Group& b) { return a.whole.MeanDepthMm() < b.whole.MeanDepthMm(); });
  for (int round = 0; round < o.tuning.satellite_rounds; ++round) {
    bool added = false;
    for (Group& g : kept) {
      std::vector<bool> blocked = taken;
      for (size_t r = 0; r < labels.regions.size(); ++r) blocked[r] = blocked[r] || pass[r] > g.pass;
      if (!segment_steps::AddNearContacts(frame, labels, g.whole, o, &g.keep, &blocked)) continue;
      added = true;
      for (size_t r = 0; r < labels.regions.size(); ++r) taken[r] = taken[r] || g.keep[r];
    }
    if (!added) break;
  }
  *people = std::move(kept);
}

// The doubtful regions no person took (Assemble gave them to nobody), each alone.
void DoubtfulPeople(const DepthFrame& frame, const Labelled& l, const std::vector<Group>& people,
                    const std::vector<Pick>& doubtful, const SegmenterOptions& o, std::vector<SegmentedPerson>* out) {
  for (const Pick& p : doubtful) {
    const size_t r = static_cast<size_t>(p.region);
    bool taken = false;
    for (const Group& g : people) taken = taken || g.keep[r];
    if (taken) continue;
    std::vector<bool> keep(l.labels.regions.size(), false);
    keep[r] = true;
    segment_steps::Person found = segment_steps::MaskAndStats(frame, l.labels, p.region, keep, o);
    out->push_back({std::move(found.mask), found.stats, p.plane_share, l.cut[r]});
  }
}

// Orders `people` nearest first (median depth; ties: smaller min_u) and keeps the
// `max_people` nearest; returns how many were left out.
size_t KeepNearest(int max_people, std::vector<SegmentedPerson>* people) {
  std::stable_sort(people->begin(), people->end(), [](const SegmentedPerson& a, const SegmentedPerson& b) {
    if (a.stats.median_depth_mm != b.stats.median_depth_mm) return a.stats.median_depth_mm < b.stats.median_depth_mm;
    return a.stats.min_u < b.stats.min_u;
  });
  if (people->size() <= static_cast<size_t>(max_people)) return 0;
  const size_t beyond = people->size() - static_cast<size_t>(max_people);
  people->resize(static_cast<size_t>(max_people));
  return beyond;
}

}  // namespace

Result<PeopleSegmentation> SegmentPeople(const DepthFrame& frame, const SegmenterOptions& o, int max_people,
                                         const PeopleTuning& t) {
  using namespace segment_steps;
  if (Status bad = CheckFrame(frame); !bad.ok()) return bad;
  if (max_people < 1 || max_people > kMaxSegmentPeople)
    return Status::InvalidArgument("max_people " + std::to_string(max_people) + " is not 1.." +
                                   std::to_string(kMaxSegmentPeople));
  PeopleSegmentation out;
  const Prepared prep = Prepare(frame, o);
  out.floor = prep.floor;
  out.floor_removed = prep.floor.valid;
  out.threshold_mm = prep.threshold_mm;
  out.split = prep.split;
  Labelled l;
  std::vector<int> pass;
  if (prep.background_split) {
    l = Label(frame, NearClass(prep.candidates, frame, prep.threshold_mm), prep.box, o, t);
    out.background_split = !l.picks.empty();
    if (out.background_split) {
      pass.assign(l.labels.regions.size(), 0);
      Append(&l, Label(frame, FarClass(prep.candidates, frame, prep.threshold_mm), prep.box, o, t));
      pass.resize(l.labels.regions.size(), 1);
    }
  }
  if (!out.background_split) {
    l = Label(frame, prep.candidates, prep.box, o, t);
    pass.assign(l.labels.regions.size(), 0);
  }
  const int primary = PrimaryRegion(l, pass);
  if (out.background_split && t.join_across_threshold)
    JoinAcrossThreshold(frame, o, t, primary, pass, prep.threshold_mm, &l);
  std::vector<Pick> doubtful;
  std::vector<Group> people = People(frame, l, pass, primary, t, &doubtful);
  Assemble(frame, l.labels, pass, o, t, &people);
  for (const Group& g : people) {
    Person p = MaskAndStats(frame, l.labels, g.main.region, g.keep, o);
    out.people.push_back({std::move(p.mask), p.stats, g.main.plane_share, l.cut[static_cast<size_t>(g.main.region)]});
  }
  DoubtfulPeople(frame, l, people, doubtful, o, &out.doubtful);
  out.dropped = KeepNearest(max_people, &out.people);
  KeepNearest(max_people, &out.doubtful);  // not counted: no person is dropped
  return out;
}

PeopleMatch MatchPeople(const std::vector<Mask>& found, const std::vector<Mask>& truth, double min_iou) {
  PeopleMatch m{std::vector<int>(found.size(), -1), std::vector<int>(truth.size(), -1),
                std::vector<double>(truth.size(), 0)};
  std::vector<double> iou(found.size() * truth.size());
  for (size_t f = 0; f < found.size(); ++f)
    for (size_t t = 0; t < truth.size(); ++t) iou[f * truth.size() + t] = MaskIoU(found[f], truth[t]);
  for (;;) {
    double best = -1;
    size_t bf = 0, bt = 0;
    for (size_t f = 0; f < found.size(); ++f)
      for (size_t t = 0; t < truth.size(); ++t) {
        const double x = iou[f * truth.size() + t];
        if (m.truth_of_found[f] >= 0 || m.found_of_truth[t] >= 0 || x < min_iou || x <= best) continue;
        best = x, bf = f, bt = t;
      }
    if (best < 0) return m;
    m.truth_of_found[bf] = static_cast<int>(bt);
    m.found_of_truth[bt] = static_cast<int>(bf);
    m.iou_of_truth[bt] = best;
  }
}

}  // namespace depthcap
