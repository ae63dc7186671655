// Depth-seeing descriptors: the person's SIDE (z-y) and TOP (x-z) projections, built
// from the 3D points of the segmented person, and their Fourier descriptors. Motion
// toward the camera (a forward punch) leaves the front outline nearly unchanged but
// changes these two.
//
// Points: every mask pixel with a depth reading, unprojected with the frame's
// intrinsics in integer arithmetic only (the intrinsics converted once to Q16, cells
// in Q24, rounded by lib/fixed's rule): masks and descriptors are bit-identical on
// every machine.
//
// Grid: each view is `size` x `size` cells of `cell_mm` mm, centred across on the
// points' mean X / Y cell and in depth on their median Z cell. Points outside the
// grid or on its outermost ring (kept empty) are dropped from that view.
//   side view: u (column) = depth Z, nearest to the camera at the left;
//              v (row)    = image-down Y, head at the top.
//   top view:  u (column) = X, image right at the right;
//              v (row)    = depth Z, nearest to the camera at the top.
//
// Closing (the camera sees only the front surface): every line across depth (a row
// of the side view, a column of the top view) is filled from its nearest point's cell
// to the farther of its farthest cell + 1 and a flat back plane body_depth_mm behind
// the median depth; lines without points between the first and the last line with
// points take the run of the line before them, and a run that does not overlap its
// neighbour's is extended until they share a cell. So each view is one 4-connected
// region without holes (ExtractContour-ready). cell_mm should exceed the pixel
// footprint at the person's depth (Z / fx: 8.8 mm at 2.5 m for a 320x240 Kinect), or
// many lines get no points and copy their neighbours. Cost: O(mask pixels + size^2);
// timings in bench/descriptor_bench.cc and docs/accuracy.md.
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
  int cell_mm = 25;         // edge of one grid cell, mm; 1..1000
  int size = 96;            // cells per side of both views; 8..1024
  int body_depth_mm = 300;  // the unseen back plane behind the median depth, mm; 0..4000
  int min_points = 150;     // fewer points (on the grid) than this: NotFound; >= 1
  friend bool operator==(const ProjectionParams&, const ProjectionParams&) = default;
};

// The projection descriptors' parameters (each of the two views): M 128, K 16, both
// signs (K 8 with M 64 was measured less accurate: docs/accuracy.md); what the matcher's projection terms
// (lib/match/features.h) and the stored projection of a database frame (lib/store/motion.h, schema 4) are made with.
inline constexpr DescriptorParams kProjectionDescriptor{128, 16, true};
inline constexpr size_t kProjectionValues = 32;  // side then top, 16 each

struct ProjectionMasks {
  Mask side;               // size x size: u = depth Z, v = image-down Y (see above)
  Mask top;                // size x size: u = X, v = depth Z (see above)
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
Result<ProjectionMasks> ProjectPerson(const DepthFrame& frame, const Mask& person, const ProjectionParams& params);

// DescribeMask(side) values followed by DescribeMask(top) values: 2 * K values in
// DescriptorFrequencies() order for each view. InvalidArgument: bad descriptor params.
// NotFound: a view without a usable outline.
Result<Descriptor> DescribeProjectionMasks(const ProjectionMasks& masks, const DescriptorParams& descriptor);

// ProjectPerson + DescribeProjectionMasks; both parameter sets are validated first.
Result<Descriptor> DescribeProjections(const DepthFrame& frame, const Mask& person, const ProjectionParams& projection,
                                       const DescriptorParams& descriptor);

}  // namespace depthcap
