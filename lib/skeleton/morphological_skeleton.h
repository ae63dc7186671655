// The morphological skeleton (the paper's section 2.3, method.md step 4): 15 joints
// of the person in one depth frame, from their body mask.
//
//   1. Torso: open the body mask (erode N times, dilate N times); limbs and head
//      vanish, the torso stays. N follows the body's own thickness.
//   2. Shoulders / hips: the torso's mean width W; the first row from the top at least
//      about W wide holds the shoulders, the first from the bottom the hips.
//   3. Neck on top of the torso between the shoulders; head = the body above it.
//   4. Arms and legs: what the torso leaves; hands and feet are the geodesic
//      extremities of each limb, elbows and knees the bend of the limb's path (its
//      midpoint when straight).
//   4b. An arm with no piece beside the torso may reach toward the camera: blobs
//      of the body well in front of the torso's depth are hands (their nearest
//      points; two blobs each their side's, one blob the dominant arm's), the elbow
//      halfway to the shoulder in 3D (forward_hand.h).
//   5. 3D: a robust depth at each joint pixel (median of valid body pixels nearby),
//      plus a constant offset to the joint centre behind the body surface, through
//      the frame's pinhole intrinsics.
//
// Left and right are the person's own: the limb on the image's right (larger u) is
// the right one (Kinect images are mirrored).
//
// Thread-safety: a pure function; safe to call from several threads at once.
#pragma once

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/skeleton/skeleton_tuning.h"

namespace depthcap {

// What an installation may set: the performer's dominant hand, the smallest body it
// is to report, and where joint centres lie behind the surface the camera sees.
// Everything else is measured tuning (skeleton_tuning.h), in `tuning`.
struct SkeletonOptions {
  // Fewer body pixels than this (at 320x240; scaled by image area) is no person.
  int min_body_pixels = 200;
  // A single hand held in front of the body is the right hand's (else the left's),
  // when that arm shows no piece: one blob cannot tell a hand crossing the body from
  // the other one. MSR Action3D's protocol asks one-armed actions of the right arm.
  bool right_handed = true;
  // Joint centres lie this far behind the body surface seen by the camera, mm (the
  // torso joint tuning.torso_depth_offset_mm further still).
  float joint_depth_offset_mm = 0.0f;
  SkeletonTuning tuning;  // measured constants; the defaults are the measured values
};

// The 15 joints of the person in `mask`, in mm in the camera frame of `frame`, with
// their pixels and confidences (1 measured, 0.5 inferred such as an elbow at a
// straight arm's midpoint, lower for guesses such as a hand hidden in front of the
// body, 0 not found).
// REQUIRES nothing of the inputs; errors:
//   InvalidArgument  mask and frame differ in size, or the frame is empty;
//   NotFound         the mask holds no body (too few pixels, no torso, no depth).
Result<Skeleton> MorphologicalSkeleton(const DepthFrame& frame, const Mask& mask, const SkeletonOptions& options = {});

}  // namespace depthcap
