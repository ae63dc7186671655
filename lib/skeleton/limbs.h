// Internal to lib/skeleton: arms and legs (step 4 of morphological_skeleton.h).
#pragma once

#include <opencv2/core.hpp>

#include "lib/core/depth_frame.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "lib/skeleton/torso.h"

namespace depthcap::skeleton_internal {

struct LimbJoints {
  Point2 middle;  // elbow or knee
  Point2 end;     // hand or foot
  float middle_confidence = 0;
  float end_confidence = 0;
};

struct Limbs {
  LimbJoints left_arm, right_arm, left_leg, right_leg;
};

// What `body` (8-bit, 255 = the person) holds beyond the torso, sorted into arms and
// legs by where each piece joins the torso and on which side of it. A limb with no
// piece (an arm held in front of the body) is guessed at confidence 0.2: the hand at
// the hip beside the torso, the foot below the hip at the body's bottom. Pieces of
// fewer than `min_area` pixels (MinLimbArea of the body's pixels) are not limbs.
Limbs FindLimbs(const cv::Mat& body, const Torso& torso, int min_area, const SkeletonTuning& tuning);

// The fewest pixels a limb piece (or a hand in front of the body) may have in a body
// of `body_pixels`: tuning.min_limb_share of them, at least 4.
int MinLimbArea(int body_pixels, const SkeletonTuning& tuning);

}  // namespace depthcap::skeleton_internal
