#include "lib/descriptor/projection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "lib/fixed/fixed.h"

namespace depthcap {
namespace {

constexpr int kFactorBits = 24;  // per-column / per-row factors: Q24 cells per mm
constexpr int kPointBits = 8;    // point positions: Q8 grid cells

struct FixedIntrinsics {  // Q16 pixels
  int64_t fx, fy, cx, cy;
};

struct CellPoint {  // Q8 grid cells, not yet centred; clamped to +-2^30 (off any grid)
  int32_t x, y_down, z;
};

int32_t ClampedQ8(int64_t q24_cells) {
  constexpr int64_t kLimit = int64_t{1} << 30;
  const int64_t q8 = fixed::RoundingShiftRight(q24_cells, kFactorBits - kPointBits);
  return static_cast<int32_t>(std::clamp(q8, -kLimit, kLimit));
}

// One line across depth: the nearest and farthest depth cell of its points.
struct DepthRun {
  int64_t near = INT64_MAX;
  int64_t far = -1;
  bool empty() const { return far < 0; }
};

Status RangeError(const char* field, int value, const char* range) {
  return Status::InvalidArgument(std::string("projection params: ") + field + " = " + std::to_string(value) +
                                 " is outside " + range);
}

Result<FixedIntrinsics> ToQ16(const Intrinsics& k) {
  const auto focal_ok = [](double f) { return f >= 10 && f <= 1e5; };
  const auto centre_ok = [](double c) { return std::isfinite(c) && std::fabs(c) <= 1e4; };
  if (!focal_ok(k.fx) || !focal_ok(k.fy)) {
    return Status::InvalidArgument("frame intrinsics: fx and fy must be in 10..1e5 pixels");
  }
  if (!centre_ok(k.cx) || !centre_ok(k.cy)) {
    return Status::InvalidArgument("frame intrinsics: cx and cy must be within +-1e4 pixels");
  }
  const auto q16 = [](double v) { return static_cast<int64_t>(std::llround(v * 65536.0)); };
  return FixedIntrinsics{q16(k.fx), q16(k.fy), q16(k.cx), q16(k.cy)};
}

// (i - c) / (f * cell_mm) in Q24 for i = 0..count-1: Q24 cells per mm of depth.
std::vector<int64_t> CellFactors(int count, int64_t c_q16, int64_t f_q16, int cell_mm) {
  std::vector<int64_t> factors(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    const int64_t offset_q16 = (int64_t{i} << 16) - c_q16;
    factors[static_cast<size_t>(i)] = fixed::RoundingDivide(offset_q16 * (int64_t{1} << kFactorBits), f_q16 * cell_mm);
  }
  return factors;
}

// Every mask pixel with a reading, in Q8 grid cells.
std::vector<CellPoint> UnprojectToCells(const DepthFrame& frame, const Mask& person, const FixedIntrinsics& k,
                                        int cell_mm) {
  const std::vector<int64_t> per_column = CellFactors(frame.width, k.cx, k.fx, cell_mm);
  const std::vector<int64_t> per_row = CellFactors(frame.height, k.cy, k.fy, cell_mm);
  const int64_t cells_per_mm = fixed::RoundingDivide(int64_t{1} << kFactorBits, cell_mm);  // Q24
  std::vector<CellPoint> points;
  points.reserve(8192);
  const size_t width = static_cast<size_t>(frame.width);
  for (size_t v = 0; v < static_cast<size_t>(frame.height); ++v) {
    const uint8_t* const mask = person.data.data() + v * width;
    const uint16_t* const depth = frame.depth_mm.data() + v * width;
    const int64_t row_factor = per_row[v];
    const int w = frame.width;
    for (int u = NextSetInRow(mask, 0, w), end = u; u < w; u = NextSetInRow(mask, end, w)) {
      for (end = u; end < w && mask[end]; ++end) {  // a run of the mask
        const int64_t z = depth[end];
        if (z == 0) continue;
        points.push_back({ClampedQ8(per_column[static_cast<size_t>(end)] * z), ClampedQ8(row_factor * z),
                          ClampedQ8(z * cells_per_mm)});
      }
    }
  }
  return points;
}

// The point (Q8 cells) that goes to the middle of the grid: mean x, mean y_down,
// median z. Sums stay below 2^54: at most 2^24 points (frames up to 4096 x 4096) of
// at most 2^30 each.
CellPoint GridCentre(const std::vector<CellPoint>& points) {
  int64_t sum_x = 0, sum_y = 0;
  std::vector<int32_t> depths;
  depths.reserve(points.size());
  for (const CellPoint& p : points) {
    sum_x += p.x;
    sum_y += p.y_down;
    depths.push_back(p.z);
  }
  const auto middle = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), middle, depths.end());
  const auto n = static_cast<int64_t>(points.size());
  return {static_cast<int32_t>(fixed::RoundingDivide(sum_x, n)), static_cast<int32_t>(fixed::RoundingDivide(sum_y, n)),
          *middle};
}

// Records depth cell `depth` on line `line` when both are on the grid (outer ring
// excluded). Returns whether it was.
bool AddToRun(std::vector<DepthRun>* runs, int64_t line, int64_t depth) {
  const auto last = static_cast<int64_t>(runs->size()) - 2;
  if (line < 1 || line > last || depth < 1 || depth > last) return false;
  DepthRun& run = (*runs)[static_cast<size_t>(line)];
  run.near = std::min(run.near, depth);
  run.far = std::max(run.far, depth);
  return true;
}

struct ViewRuns {
  std::vector<DepthRun> side, top;  // per row of the side view, per column of the top
  size_t on_side = 0, on_top = 0;   // points that landed on each grid
};

// The points centred on GridCentre and sorted into the lines of both views.
ViewRuns AccumulateRuns(const std::vector<CellPoint>& points, int size) {
  const CellPoint centre = GridCentre(points);
  const int64_t half = size / 2;
  const auto cell = [half](int32_t q8, int32_t centre_q8) {
    return fixed::RoundingShiftRight(int64_t{q8} - int64_t{centre_q8}, kPointBits) + half;
  };
  ViewRuns runs{std::vector<DepthRun>(static_cast<size_t>(size)), std::vector<DepthRun>(static_cast<size_t>(size))};
  for (const CellPoint& p : points) {
    const int64_t depth = cell(p.z, centre.z);
    runs.on_side += AddToRun(&runs.side, cell(p.y_down, centre.y_down), depth) ? 1 : 0;
    runs.on_top += AddToRun(&runs.top, cell(p.x, centre.x), depth) ? 1 : 0;
  }
  return runs;
}

// Closing rule steps 1 and 2 (projection.h): solid runs reaching at least the back
// plane (a depth cell), each overlapping the last, from the first line with points
// to the last.
void CloseRuns(std::vector<DepthRun>* runs, int64_t back_cell) {
  const auto is_set = [](const DepthRun& r) { return !r.empty(); };
  const auto first = std::find_if(runs->begin(), runs->end(), is_set);
  if (first == runs->end()) return;
  const auto end = std::find_if(runs->rbegin(), runs->rend(), is_set).base();
  const auto last_cell = static_cast<int64_t>(runs->size()) - 2;
  for (auto run = first; run != end; ++run) {
    if (run->empty()) {
      *run = *(run - 1);
      continue;
    }
    run->far = std::min(std::max(run->far + 1, back_cell), last_cell);
    if (run == first) continue;
    run->near = std::min(run->near, (run - 1)->far);
    run->far = std::max(run->far, (run - 1)->near);
  }
}

Mask RunsToMask(const std::vector<DepthRun>& runs, bool depth_across) {
  const int size = static_cast<int>(runs.size());
  Mask mask(size, size);
  for (int line = 0; line < size; ++line) {
    const DepthRun& run = runs[static_cast<size_t>(line)];
    if (run.empty()) continue;
    for (auto d = static_cast<int>(run.near); d <= static_cast<int>(run.far); ++d) {
      if (depth_across) {
        mask.at(d, line) = 1;
      } else {
        mask.at(line, d) = 1;
      }
    }
  }
  return mask;
}

Status CheckInputs(const DepthFrame& frame, const Mask& person, const ProjectionParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateProjectionParams(params));
  if (frame.width <= 0 || frame.height <= 0 || frame.width > 4096 || frame.height > 4096 ||
      frame.depth_mm.size() != static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height)) {
    return Status::InvalidArgument("projection: frame is not 1..4096 pixels each way with width*height samples");
  }
  if (person.width != frame.width || person.height != frame.height || person.data.size() != frame.depth_mm.size()) {
    return Status::InvalidArgument("projection: mask " + std::to_string(person.width) + "x" +
                                   std::to_string(person.height) + " does not match frame " +
                                   std::to_string(frame.width) + "x" + std::to_string(frame.height));
  }
  return Status::Ok();
}

}  // namespace

Status ValidateProjectionParams(const ProjectionParams& params) {
  if (params.cell_mm < 1 || params.cell_mm > 1000) return RangeError("cell_mm", params.cell_mm, "1..1000");
  if (params.size < 8 || params.size > 1024) return RangeError("size", params.size, "8..1024");
  if (params.body_depth_mm < 0 || params.body_depth_mm > 4000) {
    return RangeError("body_depth_mm", params.body_depth_mm, "0..4000");
  }
  if (params.min_points < 1) return RangeError("min_points", params.min_points, "1..");
  return Status::Ok();
}

Result<ProjectionMasks> ProjectPerson(const DepthFrame& frame, const Mask& person, const ProjectionParams& params) {
  DEPTHCAP_RETURN_IF_ERROR(CheckInputs(frame, person, params));
  Result<FixedIntrinsics> k = ToQ16(frame.intrinsics);
  if (!k.ok()) return k.status();
  const std::vector<CellPoint> points = UnprojectToCells(frame, person, *k, params.cell_mm);
  const auto needed = static_cast<size_t>(params.min_points);
  if (points.size() < needed) {
    return Status::NotFound("projection: the person has " + std::to_string(points.size()) +
                            " pixels with depth, fewer than min_points = " + std::to_string(needed));
  }
  ViewRuns runs = AccumulateRuns(points, params.size);
  if (std::min(runs.on_side, runs.on_top) < needed) {
    return Status::NotFound("projection: only " + std::to_string(std::min(runs.on_side, runs.on_top)) +
                            " points land on a view's grid, fewer than min_points = " + std::to_string(needed));
  }
  const int64_t back_cell = params.size / 2 + fixed::RoundingDivide(params.body_depth_mm, params.cell_mm);
  CloseRuns(&runs.side, back_cell);
  CloseRuns(&runs.top, back_cell);
  return ProjectionMasks{RunsToMask(runs.side, true), RunsToMask(runs.top, false), points.size()};
}

Result<Descriptor> DescribeProjectionMasks(const ProjectionMasks& masks, const DescriptorParams& descriptor) {
  Result<Descriptor> side = DescribeMask(masks.side, descriptor);
  if (!side.ok()) return side.status().WithContext("side view");
  Result<Descriptor> top = DescribeMask(masks.top, descriptor);
  if (!top.ok()) return top.status().WithContext("top view");
  side->values.insert(side->values.end(), top->values.begin(), top->values.end());
  return side;
}

Result<Descriptor> DescribeProjections(const DepthFrame& frame, const Mask& person, const ProjectionParams& projection,
                                       const DescriptorParams& descriptor) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateDescriptorParams(descriptor));
  Result<ProjectionMasks> masks = ProjectPerson(frame, person, projection);
  if (!masks.ok()) return masks.status();
  return DescribeProjectionMasks(*masks, descriptor);
}

}  // namespace depthcap
