#include "lib/pose/silhouette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "lib/pose/point_math.h"

namespace depthcap {
namespace {

// Cells around the person kept in a view: points beyond them are measured to the
// crop's edge and onward in a straight line.
constexpr int kMarginCells = 12;
constexpr int kFar = 255;  // chamfer saturation, thirds of a cell

using Bone = std::pair<Joint, Joint>;
// The limbs, and the torso's outline (shoulder to hip) so its sides are explained.
constexpr std::array<Bone, 16> kBones = {{
    {Joint::kHead, Joint::kNeck},
    {Joint::kNeck, Joint::kLeftShoulder},
    {Joint::kNeck, Joint::kRightShoulder},
    {Joint::kLeftShoulder, Joint::kLeftElbow},
    {Joint::kLeftElbow, Joint::kLeftHand},
    {Joint::kRightShoulder, Joint::kRightElbow},
    {Joint::kRightElbow, Joint::kRightHand},
    {Joint::kNeck, Joint::kTorso},
    {Joint::kTorso, Joint::kLeftHip},
    {Joint::kTorso, Joint::kRightHip},
    {Joint::kLeftShoulder, Joint::kLeftHip},
    {Joint::kRightShoulder, Joint::kRightHip},
    {Joint::kLeftHip, Joint::kLeftKnee},
    {Joint::kLeftKnee, Joint::kLeftFoot},
    {Joint::kRightHip, Joint::kRightKnee},
    {Joint::kRightKnee, Joint::kRightFoot},
}};

const Point3& At(const Skeleton& s, Joint j) { return s[j].position; }

// Two-pass 3-4 chamfer distance to the nonzero cells of `depth` (w x h), saturating.
// Computed on a copy with a one-cell border of far cells, so no pass checks bounds.
// Each row takes the row before it (done) in a loop the compiler vectorises, then its
// own neighbour along the row, in order. Distances stay below 2^15 (kFar + 4).
std::vector<uint8_t> Chamfer(const std::vector<uint16_t>& depth, int w, int h) {
  const size_t pw = static_cast<size_t>(w) + 2, rows = static_cast<size_t>(h);
  std::vector<int16_t> d(pw * (rows + 2), kFar);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      if (depth[static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u)]) {
        d[(static_cast<size_t>(v) + 1) * pw + static_cast<size_t>(u) + 1] = 0;
      }
    }
  }
  const auto from_row = [pw](int16_t* __restrict row, const int16_t* __restrict other) {
    for (size_t u = 1; u < pw - 1; ++u) {
      const int diagonal = std::min(other[u - 1], other[u + 1]) + 4;
      row[u] = static_cast<int16_t>(std::min({static_cast<int>(row[u]), other[u] + 3, diagonal}));
    }
  };
  for (size_t v = 1; v <= rows; ++v) {
    int16_t* row = &d[v * pw];
    from_row(row, row - pw);
    for (size_t u = 1; u < pw - 1; ++u) row[u] = std::min(row[u], static_cast<int16_t>(row[u - 1] + 3));
  }
  for (size_t v = rows; v >= 1; --v) {
    int16_t* row = &d[v * pw];
    from_row(row, row + pw);
    for (size_t u = pw - 2; u >= 1; --u) row[u] = std::min(row[u], static_cast<int16_t>(row[u + 1] + 3));
  }
  std::vector<uint8_t> out(static_cast<size_t>(w) * rows);
  for (size_t v = 0; v < rows; ++v) {
    for (size_t u = 0; u < static_cast<size_t>(w); ++u) {
      out[v * static_cast<size_t>(w) + u] = static_cast<uint8_t>(std::min<int>(d[(v + 1) * pw + u + 1], kFar));
    }
  }
  return out;
}

// A segment a-b in pixels with what every distance to it needs: b - a and its
// squared length.
struct PixelSegment {
  Point2 a;
  float bx = 0, by = 0, len2 = 0;
  PixelSegment() = default;
  PixelSegment(const Point2& from, const Point2& to)
      : a(from), bx(to.u - from.u), by(to.v - from.v), len2(bx * bx + by * by) {}
};

// Squared distance from point p to the segment, in pixels.
float SegmentDistance2(const Point2& p, const PixelSegment& s) {
  const float px = p.u - s.a.u, py = p.v - s.a.v;
  const float t = s.len2 > 0 ? std::clamp((px * s.bx + py * s.by) / s.len2, 0.0f, 1.0f) : 0.0f;
  const float dx = px - t * s.bx, dy = py - t * s.by;
  return dx * dx + dy * dy;
}

// How far outside the silhouette the point at pixel `px` lies, in cells.
float OutsideCells(const PersonView& view, const Point2& px) {
  const float fu = px.u / static_cast<float>(view.step) - static_cast<float>(view.origin_u);
  const float fv = px.v / static_cast<float>(view.step) - static_cast<float>(view.origin_v);
  const int cu = std::clamp(pose_math::RoundToInt(fu), 0, view.width - 1);
  const int cv = std::clamp(pose_math::RoundToInt(fv), 0, view.height - 1);
  const float beyond = std::hypot(fu - static_cast<float>(cu), fv - static_cast<float>(cv));
  const float inside =
      static_cast<float>(
          view.outside[static_cast<size_t>(cv) * static_cast<size_t>(view.width) + static_cast<size_t>(cu)]) /
      3.0f;
  return inside + (beyond > 0.5f ? beyond : 0.0f);
}

// The person's depth at pixel `px`, 0 where it is not the person.
uint16_t DepthAt(const PersonView& view, const Point2& px) {
  const int cu = pose_math::RoundToInt(px.u / static_cast<float>(view.step)) - view.origin_u;
  const int cv = pose_math::RoundToInt(px.v / static_cast<float>(view.step)) - view.origin_v;
  if (cu < 0 || cv < 0 || cu >= view.width || cv >= view.height) return 0;
  return view.depth_mm[static_cast<size_t>(cv) * static_cast<size_t>(view.width) + static_cast<size_t>(cu)];
}

// Calls visit(point) for each of SilhouettePoints(s, params), in that order, without
// holding them (FitSilhouette runs per candidate per frame).
template <typename Visit>
void ForEachSilhouettePoint(const Skeleton& s, const SilhouetteParams& params, Visit&& visit) {
  auto lower_leg = [](Joint j) { return j == Joint::kLeftFoot || j == Joint::kRightFoot; };
  for (size_t j = 0; j < kJointCount; ++j) {
    const Joint joint = static_cast<Joint>(j);
    if (joint == Joint::kTorso || (!params.lower_legs && lower_leg(joint))) continue;
    visit(SilhouettePoint{s.joints[j].position, joint, joint});
  }
  const int samples = std::max(0, params.bone_samples);
  for (const Bone& b : kBones) {
    if (!params.lower_legs && lower_leg(b.second)) continue;
    const Point3 &a = At(s, b.first), &c = At(s, b.second);
    for (int i = 1; i <= samples; ++i) {
      const float t = static_cast<float>(i) / static_cast<float>(samples + 1);
      visit(SilhouettePoint{{a.x + t * (c.x - a.x), a.y + t * (c.y - a.y), a.z + t * (c.z - a.z)}, b.first, b.second});
    }
  }
}

// A projected bone and its bounding box, pixels.
struct BoxedSegment {
  PixelSegment segment;
  float min_u = 0, max_u = 0, min_v = 0, max_v = 0;
};

// Lower bounds on SegmentDistance2 from a point's squared distance to a bone's box,
// shrunk by a margin far beyond float rounding, so a bone they rule out could not
// have been the nearest (the nearest distance comes out bit for bit as without them).
float Below(float box_distance2) { return box_distance2 * (1.0f - 1e-3f) - 1e-3f; }

// How far a row of cells lies above or below a bone's box: squared, pixels.
struct RowBone {
  float dv2 = 0;
  float below = 0;  // Below(dv2): no cell of the row is nearer the bone
  size_t bone = 0;
};

// Sorts rows[0, n) by dv2, ascending. An insertion sort: the order of the previous
// row of cells is kept from row to row and is nearly right for the next.
void SortByRowDistance(RowBone* rows, size_t n) {
  for (size_t i = 1; i < n; ++i) {
    const RowBone x = rows[i];
    size_t j = i;
    for (; j > 0 && x.dv2 < rows[j - 1].dv2; --j) rows[j] = rows[j - 1];
    rows[j] = x;
  }
}

// The mean, over the person's cells, of their distance beyond the cover radius from
// the nearest projected bone. Per row of cells the bones are ordered by their
// vertical distance, so a cell stops looking once that alone is farther than the
// nearest bone found; the last cell's nearest bone goes first.
float MeanCoverCost(const Skeleton& s, const PersonView& view, const Intrinsics& k, const SilhouetteParams& params) {
  std::array<BoxedSegment, kBones.size()> bones{};  // b - a and its length once, not per cell
  size_t nb = 0;
  for (const Bone& b : kBones) {
    const Point3 &a = At(s, b.first), &c = At(s, b.second);
    if (!(a.z > 0 && c.z > 0)) continue;
    const Point2 pa = Project(k, a), pc = Project(k, c);
    bones[nb++] = {PixelSegment(pa, pc), std::min(pa.u, pc.u), std::max(pa.u, pc.u), std::min(pa.v, pc.v),
                   std::max(pa.v, pc.v)};
  }
  if (nb == 0) return params.cap_mm;
  double sum = 0;
  long n = 0;
  size_t last = 0;  // the previous cell's nearest bone
  std::array<RowBone, kBones.size()> order{};
  for (size_t i = 0; i < nb; ++i) order[i].bone = i;
  const int stride = std::max(1, params.cover_stride);
  const bool spans = view.row_first.size() == static_cast<size_t>(view.height) &&
                     view.row_last.size() == static_cast<size_t>(view.height);
  for (int cv = 0; cv < view.height; cv += stride) {
    // The row's person cells on the stride's grid: any order of rows and bones finds
    // the same nearest distances (a minimum; the pruning rules out only farther bones).
    const int first_cell = spans ? view.row_first[static_cast<size_t>(cv)] : 0;
    const int last_cell = spans ? view.row_last[static_cast<size_t>(cv)] : view.width - 1;
    if (first_cell > last_cell) continue;
    const float pv = static_cast<float>((view.origin_v + cv) * view.step);
    for (size_t j = 0; j < nb; ++j) {
      const BoxedSegment& b = bones[order[j].bone];
      const float dv = std::max(0.0f, std::max(b.min_v - pv, pv - b.max_v));
      order[j].dv2 = dv * dv;
      order[j].below = Below(order[j].dv2);
    }
    SortByRowDistance(order.data(), nb);
    for (int cu = (first_cell + stride - 1) / stride * stride; cu <= last_cell; cu += stride) {
      const uint16_t z =
          view.depth_mm[static_cast<size_t>(cv) * static_cast<size_t>(view.width) + static_cast<size_t>(cu)];
      if (z == 0) continue;
      const Point2 p{static_cast<float>((view.origin_u + cu) * view.step), pv};
      float nearest2 = std::min(1e18f, SegmentDistance2(p, bones[last].segment));
      for (size_t j = 0; j < nb && !(order[j].below > nearest2); ++j) {
        const size_t i = order[j].bone;
        const float du = std::max(0.0f, std::max(bones[i].min_u - p.u, p.u - bones[i].max_u));
        if (i == last || Below(du * du + order[j].dv2) > nearest2) continue;
        const float d2 = SegmentDistance2(p, bones[i].segment);
        if (d2 < nearest2) nearest2 = d2, last = i;
      }
      const float mm = std::sqrt(nearest2) * static_cast<float>(z) / static_cast<float>(k.fx);
      sum += std::min(params.cap_mm, std::max(0.0f, mm - params.cover_radius_mm)), ++n;
    }
  }
  return n ? static_cast<float>(sum / static_cast<double>(n)) : 0.0f;
}

}  // namespace

PersonView ViewFromCells(int step, int origin_u, int origin_v, int width, int height, std::vector<uint16_t> depth_mm) {
  PersonView v;
  if (width <= 0 || height <= 0 || depth_mm.size() != static_cast<size_t>(width) * static_cast<size_t>(height))
    return v;
  v.step = std::max(1, step);
  v.origin_u = origin_u - kMarginCells, v.origin_v = origin_v - kMarginCells;
  v.width = width + 2 * kMarginCells, v.height = height + 2 * kMarginCells;
  v.depth_mm.assign(static_cast<size_t>(v.width) * static_cast<size_t>(v.height), 0);
  for (int r = 0; r < height; ++r) {
    std::copy_n(depth_mm.begin() + static_cast<long>(r) * width, width,
                v.depth_mm.begin() + static_cast<long>(r + kMarginCells) * v.width + kMarginCells);
  }
  v.outside = Chamfer(v.depth_mm, v.width, v.height);
  v.row_first.assign(static_cast<size_t>(v.height), v.width);
  v.row_last.assign(static_cast<size_t>(v.height), -1);
  for (int r = 0; r < v.height; ++r) {
    const uint16_t* row = &v.depth_mm[static_cast<size_t>(r) * static_cast<size_t>(v.width)];
    int first = 0, last = v.width - 1;
    while (first < v.width && row[first] == 0) ++first;
    while (last >= first && row[last] == 0) --last;
    if (first > last) continue;
    v.row_first[static_cast<size_t>(r)] = first;
    v.row_last[static_cast<size_t>(r)] = last;
  }
  return v;
}

PersonView ViewPerson(const DepthFrame& frame, const Mask& mask, int step) {
  if (frame.empty() || mask.width != frame.width || mask.height != frame.height) return {};
  step = std::max(1, step);
  const int w = (frame.width + step - 1) / step, h = (frame.height + step - 1) / step;
  int u0 = w, v0 = h, u1 = -1, v1 = -1;
  auto sample = [&](int cu, int cv) -> uint16_t {
    const int u = cu * step, v = cv * step;
    return mask.at(u, v) ? frame.at(u, v) : 0;
  };
  for (int cv = 0; cv < h; ++cv) {  // the mask's set pixels on the grid, skipping the rest a word at a time
    const uint8_t* row = &mask.data[mask.index(0, cv * step)];
    for (int u = NextSetInRow(row, 0, frame.width), end = u; u < frame.width; u = NextSetInRow(row, end, frame.width)) {
      for (end = u; end < frame.width && row[end]; ++end) {
      }
      for (int cu = (u + step - 1) / step; cu * step < end; ++cu) {  // the run's grid columns
        if (sample(cu, cv) == 0) continue;
        u0 = std::min(u0, cu), v0 = std::min(v0, cv), u1 = std::max(u1, cu), v1 = std::max(v1, cv);
      }
    }
  }
  if (u1 < 0) return {};
  const int cw = u1 - u0 + 1, ch = v1 - v0 + 1;
  std::vector<uint16_t> cells(static_cast<size_t>(cw) * static_cast<size_t>(ch));
  for (int cv = 0; cv < ch; ++cv) {
    for (int cu = 0; cu < cw; ++cu)
      cells[static_cast<size_t>(cv) * static_cast<size_t>(cw) + static_cast<size_t>(cu)] = sample(u0 + cu, v0 + cv);
  }
  return ViewFromCells(step, u0, v0, cw, ch, std::move(cells));
}

PersonCells CellsOf(const PersonView& view) {
  PersonCells c;
  if (view.empty()) return c;
  c.origin_u = view.origin_u + kMarginCells, c.origin_v = view.origin_v + kMarginCells;
  c.width = view.width - 2 * kMarginCells, c.height = view.height - 2 * kMarginCells;
  c.depth_mm.resize(static_cast<size_t>(c.width) * static_cast<size_t>(c.height));
  for (int r = 0; r < c.height; ++r) {
    std::copy_n(view.depth_mm.begin() + static_cast<long>(r + kMarginCells) * view.width + kMarginCells, c.width,
                c.depth_mm.begin() + static_cast<long>(r) * c.width);
  }
  return c;
}

std::vector<SilhouettePoint> SilhouettePoints(const Skeleton& s, const SilhouetteParams& params) {
  std::vector<SilhouettePoint> points;
  points.reserve(kJointCount + kBones.size() * static_cast<size_t>(std::max(0, params.bone_samples)));
  ForEachSilhouettePoint(s, params, [&](const SilhouettePoint& p) { points.push_back(p); });
  return points;
}

float SilhouettePointCost(const Point3& p, const PersonView& view, const Intrinsics& k,
                          const SilhouetteParams& params) {
  if (!(p.z > 0)) return params.cap_mm;  // behind the camera, or not a number
  const Point2 px = Project(k, p);
  const float outside = OutsideCells(view, px);
  float cost = 0;
  if (outside > 0) {
    cost = outside * static_cast<float>(view.step) * p.z / static_cast<float>(k.fx);
  } else {
    const float surface = DepthAt(view, px);
    cost = std::max(0.0f, surface - params.front_tolerance_mm - p.z);
  }
  return std::min(cost, params.cap_mm);
}

SilhouetteFit FitSilhouette(const Skeleton& s, const PersonView& view, const Intrinsics& k,
                            const SilhouetteParams& params) {
  SilhouetteFit fit;
  if (view.empty() || k.fx <= 0) return fit;
  double sum = 0;
  size_t count = 0;
  ForEachSilhouettePoint(s, params, [&](const SilhouettePoint& p) {
    sum += SilhouettePointCost(p.position, view, k, params);
    ++count;
  });
  fit.points = count == 0 ? 0.0f : static_cast<float>(sum / static_cast<double>(count));
  fit.cover = MeanCoverCost(s, view, k, params);
  return fit;
}

std::vector<JointWeights> SilhouetteWeights(const std::vector<SilhouetteFit>& fits, float tau_mm) {
  JointWeights ones{};
  ones.fill(1.0f);
  std::vector<JointWeights> w(fits.size(), ones);
  if (tau_mm <= 0 || fits.empty()) return w;
  float best = fits[0].total();
  for (const SilhouetteFit& f : fits) best = std::min(best, f.total());
  for (size_t i = 0; i < fits.size(); ++i) w[i].fill(std::exp(-(fits[i].total() - best) / tau_mm));
  return w;
}

}  // namespace depthcap
