// Depth-comparison features (Shotton et al. 2011), in integer arithmetic:
//
//   f(x) = d(x + u / d(x)) - d(x + v / d(x))
//
// d = the person's depth in mm; a probe off the person reads d(x) + kOffPersonStepMm
// (a large step behind the pixel itself, not a fixed far depth: a feature that leaves
// the body then gives the same value for a person at 1.5 m and at 4 m). u, v offsets
// in pixel * mm, so a feature spans the same body distance at any depth. The division
// is by a Q24 reciprocal of d(x), rounded (exactly as ProbeOffset says), so every
// machine computes the same probe pixels and the same integer value.
//
// Thread-safety: pure functions.
#pragma once

#include <cstdint>

#include "lib/fixed/fixed.h"
#include "lib/forest/patch.h"

namespace depthcap::forest {

inline constexpr int kReciprocalBits = 24;

// What a probe off the person reads, behind the pixel's own depth, mm: more than any
// body's depth extent, so leaving the body is a large, constant step. (Shotton et al.
// 2011 read a large constant instead, which makes the step depend on the depth: with
// 10000 mm, a model trained on MSR Action3D's people at 2.2-3 m posed people moved
// 0.9 m farther 126 mm off on average, against 85 mm now; docs/forest.md.)
inline constexpr int32_t kOffPersonStepMm = 8000;

// Two probe offsets, pixel * mm (image u right, v down).
struct DepthFeature {
  int32_t ux = 0, uy = 0;
  int32_t vx = 0, vy = 0;
  friend bool operator==(const DepthFeature&, const DepthFeature&) = default;
};

// floor(2^24 / depth). REQUIRES: depth_mm > 0.
inline int32_t DepthReciprocal(int32_t depth_mm) { return (int32_t{1} << kReciprocalBits) / depth_mm; }

// An offset in pixel * mm divided by the depth whose reciprocal is `reciprocal`:
// floor((offset * reciprocal + 2^23) / 2^24), whole pixels.
inline int64_t ProbeOffset(int32_t offset, int32_t reciprocal) {
  return fixed::RoundingShiftRight(int64_t{offset} * reciprocal, kReciprocalBits);
}

// The person pixel a feature is evaluated at.
struct ProbeOrigin {
  int u = 0, v = 0;        // frame pixel
  int32_t depth_mm = 0;    // its depth, > 0
  int32_t reciprocal = 0;  // DepthReciprocal(depth_mm)
};

// What a probe at frame pixel (u, v) reads for a feature at `x`.
inline int32_t ProbeDepth(const DepthPatch& p, int64_t u, int64_t v, const ProbeOrigin& x) {
  const int32_t d = p.Read(u, v);
  return d != 0 ? d : x.depth_mm + kOffPersonStepMm;
}

// f at `x`.
inline int32_t FeatureValue(const DepthPatch& p, const DepthFeature& f, const ProbeOrigin& x) {
  const int32_t a = ProbeDepth(p, x.u + ProbeOffset(f.ux, x.reciprocal), x.v + ProbeOffset(f.uy, x.reciprocal), x);
  const int32_t b = ProbeDepth(p, x.u + ProbeOffset(f.vx, x.reciprocal), x.v + ProbeOffset(f.vy, x.reciprocal), x);
  return a - b;
}

}  // namespace depthcap::forest
