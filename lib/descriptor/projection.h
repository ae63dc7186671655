// Depth-seeing descriptors: the person's SIDE (z-y) and TOP (x-z) projections, built
// from the 3D points of the segmented person, and their Fourier descriptors. Motion
// toward the camera (a forward punch) leaves the front outline nearly unchanged but
// changes these two.
//
// Points: every mask pixel with a depth reading, unprojected with the frame's
// intrinsics (depth_frame.h) in integer arithmetic only: fx, fy, cx, cy are converted
// once per call to Q16, a per-column factor (u - cx) / (fx * cell_mm) and a per-row
// factor (v - cy) / (fy * cell_mm) are made in Q24 by integer division, and each point
// then costs multiplications and shifts: X = (u - cx) * Z / fx, Y_down = (v - cy) * Z / fy
// and Z, in Q24 grid cells, rounded to whole cells (lib/fixed rounding rule). No
// floating point after the Q16 conversion: masks and descriptors are bit-identical on
// every machine.
//
// Grid: each view is `size` x `size` cells of `cell_mm` mm. It is centred on the
// person: across on the mean X / Y cell of the points (rounded), in depth on their
// median Z cell, so the views do not depend on where the person stands (the
// descriptors are translation invariant anyway; centring only keeps the person on the
// grid). Points whose cell falls outside the grid, or on its outermost ring (kept
// empty so the outline never touches the border), are dropped from that view.
//   side view: u (column) = depth Z, nearest to the camera at the left;
//              v (row)    = image-down Y, head at the top.
//   top view:  u (column) = X, image right at the right;
//              v (row)    = depth Z, nearest to the camera at the top.
//
// Closing rule (the camera sees only the front surface, so raw occupancy is thin):
//   1. For every line across depth (a row of the side view, a column of the top view)
//      the nearest and the farthest depth cell of its points are kept. The line is
//      filled from its nearest cell to the farther of (its farthest cell + 1) and the
//      back plane, body_depth_mm (rounded to whole cells) behind the grid's centre
//      depth (the median): what the camera cannot see is taken to be body with a
//      flat back, so only the seen front profile and surfaces seen deeper than the
//      back plane shape the outline, not how much of a flank the viewpoint reveals.
//   2. Lines without points between the first and the last line with points take the
//      run of the line before them; a run that does not overlap the previous line's
//      run is extended toward it until they share a cell.
// Every line's run is therefore solid, at least two cells long and overlaps its
// neighbour's: each view is one 4-connected region without holes (ExtractContour-
// ready). cell_mm should exceed the pixel footprint at the person's depth (Z / fx:
// 8.8 mm at 2.5 m, 14 mm at 4 m for a 320x240 Kinect), or many lines get no points
// and copy their neighbours.
//
// Cost: one pass over the frame reading the mask (8 bytes at a time where unset); per
// mask pixel with a reading 3 integer multiplications, a few additions, shifts and
// clamps, and later 3 subtractions and shifts and 4 min/max updates; an O(n) median
// (nth_element) over the depths; then O(size^2) to fill the two masks and two
// DescribeMask calls. Allocates the point list (12 bytes a point) and two size x size
// masks. Measured (bench/descriptor_bench.cc, 320x240, a 6155-pixel person, x86-64
// 2.2 GHz, CPU time): ProjectPerson 0.11 ms, DescribeProjections 0.15 ms (M = 64,
// K = 8) to 0.16 ms (M = 128, K = 16).
//
// Thread-safety: pure functions; concurrent calls are safe.
#pragma once

#include <cstddef>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/status.h"
#include "lib/descriptor/descriptor.h"

namespace depthcap {

// The defaults fit a standing adult (1800 mm tall, arms up to about 2300 mm; 600-1000 mm
// deep with arms forward) with room to spare: 96 cells of 25 mm = 2400 mm each way.
struct ProjectionParams {
  int cell_mm = 25;          // edge of one grid cell, mm; 1..1000
  int size = 96;             // cells per side of both views; 8..1024
  int body_depth_mm = 300;   // the unseen back plane behind the median depth, mm; 0..4000
  int min_points = 150;      // fewer points (on the grid) than this: NotFound; >= 1
  friend bool operator==(const ProjectionParams&, const ProjectionParams&) = default;
};

// The projection descriptors' parameters (each of the two views): M 128, K 16, both
// signs (K 8 with M 64 was measured less accurate: docs/accuracy.md); what the matcher's projection terms (lib/match/features.h) and the stored
// projection of a database frame (lib/store/motion.h, schema 4) are made with.
inline constexpr DescriptorParams kProjectionDescriptor{128, 16, true};
inline constexpr size_t kProjectionValues = 32;  // side then top, 16 each

struct ProjectionMasks {
  Mask side;             // size x size: u = depth Z, v = image-down Y (see above)
  Mask top;              // size x size: u = X, v = depth Z (see above)
  size_t point_count = 0;  // mask pixels with a depth reading
};

// InvalidArgument naming the field outside its range (see ProjectionParams).
Status ValidateProjectionParams(const ProjectionParams& params);

// The side and top views of the person's mask pixels in `frame`.
// InvalidArgument: bad params; mask and frame of different sizes; a frame outside
// 1..4096 pixels each way or whose depth_mm does not hold width*height samples; fx or
// fy outside 10..1e5 pixels, cx or cy beyond +-1e4 pixels (these bounds keep every
// intermediate below 2^63). NotFound: fewer than params.min_points mask pixels with a
// reading, or fewer than that land on the grid of either view.
Result<ProjectionMasks> ProjectPerson(const DepthFrame& frame, const Mask& person,
                                      const ProjectionParams& params);

// DescribeMask(side) values followed by DescribeMask(top) values: 2 * K values in
// DescriptorFrequencies() order for each view. InvalidArgument: bad descriptor params.
// NotFound: a view without a usable outline.
Result<Descriptor> DescribeProjectionMasks(const ProjectionMasks& masks, const DescriptorParams& descriptor);

// ProjectPerson + DescribeProjectionMasks; both parameter sets are validated first.
Result<Descriptor> DescribeProjections(const DepthFrame& frame, const Mask& person,
                                       const ProjectionParams& projection,
                                       const DescriptorParams& descriptor);

}  // namespace depthcap
