// Internal to lib/skeleton: hands held in front of the body (step 4b of
// morphological_skeleton.h). An arm reaching toward the camera (a punch, a catch, a
// drawing gesture) overlaps the torso in the silhouette, so the opening finds no arm
// piece for it; the depth still shows it, nearer than the torso.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "lib/core/depth_frame.h"
#include "lib/skeleton/limbs.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "lib/skeleton/torso.h"

namespace depthcap::skeleton_internal {

struct ForwardBlob {
  Point2 nearest;          // the blob's pixel nearest the camera: the hand (a fist toward it)
  bool left_side = false;  // the blob's box centre lies left of the torso's centre
};

// The body's pixels above the hip row that lie at least options.forward_hand_mm
// nearer than `torso_depth_mm` (the torso's median depth), in 8-connected blobs of
// at least `min_area` pixels: the two largest, largest first (none when
// forward_hand_mm <= 0).
std::vector<ForwardBlob> FindForwardBlobs(const DepthFrame& frame, const cv::Mat& body, const Torso& torso,
                                          float torso_depth_mm, int min_area, const SkeletonOptions& options);

// Which arm each blob is the hand of, when FindLimbs only guessed that arm (confidence
// < 1): two blobs, each its own side's; one blob, the dominant arm's
// (options.right_handed; one blob cannot tell a hand crossing the body from the other
// one, and beside an arm seen as a piece it is mostly that arm's forearm, so it goes
// to no other arm). The hand is set measured (confidence 1), the
// elbow inferred (0.5; its pixel is re-placed in 3D by the caller). Returns which
// arms took a hand.
struct ForwardArms {
  bool left = false, right = false;
};
ForwardArms TakeForwardHands(const std::vector<ForwardBlob>& blobs, const SkeletonOptions& options, Limbs* limbs);

}  // namespace depthcap::skeleton_internal
