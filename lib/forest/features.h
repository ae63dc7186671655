// Depth-comparison features (Shotton et al. 2011), in integer arithmetic:
//
//   f(x) = d(x + u / d(x)) - d(x + v / d(x))
//
// d = the person's depth in mm (kBackgroundMm off the person, patch.h); u, v offsets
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

// f at frame pixel (u, v), whose depth has the reciprocal `reciprocal`.
inline int32_t FeatureValue(const DepthPatch& p, const DepthFeature& f, int u, int v, int32_t reciprocal) {
  const int32_t a = p.Read(u + ProbeOffset(f.ux, reciprocal), v + ProbeOffset(f.uy, reciprocal));
  const int32_t b = p.Read(u + ProbeOffset(f.vx, reciprocal), v + ProbeOffset(f.vy, reciprocal));
  return a - b;
}

}  // namespace depthcap::forest
