// The matched database skeleton moved and scaled onto the live person, and fused with
// the live morphological skeleton.
//
// Anchor: the person's 3D centroid (mm) and metric height (bounding-box rows at the
// median depth through fy), both from lib/segment's statistics. The database skeleton
// is scaled about its own person's centroid by live height / database height (clamped
// to [min_scale, max_scale]) and translated so that centroid lands on the live one.
//
// Thread-safety: pure functions.
#pragma once
#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/store/motion.h"

namespace depthcap {

struct PersonAnchor {
  Point3 centroid_mm;   // mm
  float height_mm = 0;  // mm, 0 = unknown (no scaling)
};

// From stored statistics and the focal length fy (pixels) of their frame.
PersonAnchor AnchorOf(const StoredPersonStats& stats, double fy);

struct RetargetParams {
  float min_scale = 0.8f;
  float max_scale = 1.25f;
};

// `matched` (of the person `from`) placed onto the person `to`; pixels re-projected
// with `k` (joints at Z <= 0 keep their pixel). Confidences are kept.
Skeleton Retarget(const Skeleton& matched, const PersonAnchor& from, const PersonAnchor& to, const Intrinsics& k,
                  const RetargetParams& params = {});

// Per joint: live * w + retrieved * (1 - w) where the live joint has confidence >= 1
// and lies within max_gap_mm of the retrieved one, w = live_weight; otherwise the
// retrieved joint. live_weight = 0 returns `retrieved` unchanged.
struct FuseParams {
  float live_weight = 0.5f;
  float max_gap_mm = 200.0f;
};
Skeleton Fuse(const Skeleton& retrieved, const Skeleton& live, const Intrinsics& k, const FuseParams& params = {});

}  // namespace depthcap
