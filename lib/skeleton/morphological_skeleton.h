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

namespace depthcap {

struct SkeletonOptions {
  // Fewer body pixels than this (at 320x240; scaled by image area) is no person.
  int min_body_pixels = 200;
  // Opening radius as a share of the body's largest inscribed radius (the torso's
  // half-width): above the head's and limbs' half-widths, below the torso's.
  double torso_opening_share = 0.6;
  // A row is "about W wide" when it is at least this share of the torso's mean width.
  double shoulder_width_share = 0.8;
  double hip_width_share = 0.8;
  // The opening keeps the thighs when the legs are together, so the hip row is also
  // capped at this many torso widths W below the shoulder row (measured on MSR).
  double hip_drop_widths = 1.2;
  // Shoulder and hip joints lie inside the silhouette: moved inward from the torso's
  // edge by this share of the row's width.
  double shoulder_inset_share = 0.15;
  double hip_inset_share = 0.25;
  // A limb whose path strays less than this share of its length from the straight
  // line is straight: the elbow or knee is put at its midpoint (lower confidence).
  double straight_limb_share = 0.1;
  // Limb pieces smaller than this share of the body's pixels are noise.
  double min_limb_share = 0.004;
  // ... and pieces reaching less than this share of W from the torso (the corners
  // the opening rounds off).
  double min_limb_reach_share = 0.2;
  // A hand held in front of the body (step 4b): body pixels at least this much
  // nearer than the torso's median depth, mm (chosen on MSR's train subjects s01 s03,
  // docs/accuracy.md); 0: not looked for.
  float forward_hand_mm = 300.0f;
  // A single such blob is the right hand's (else the left's), when that arm shows no
  // piece: one blob cannot tell a hand crossing the body from the other one. MSR
  // Action3D's protocol asks one-armed actions of the right arm.
  bool right_handed = true;
  // Window radius for a joint's depth, pixels at 320x240 (scaled with the width).
  int depth_window_radius = 2;
  // Joint centres lie this far behind the body surface seen by the camera, mm.
  float joint_depth_offset_mm = 0.0f;
  // The torso joint (the spine) lies deeper still: the torso's median surface depth
  // is this much nearer than MSR's spine joint (measured: -132 mm on s03 and s06).
  float torso_depth_offset_mm = 120.0f;
};

// The 15 joints of the person in `mask`, in mm in the camera frame of `frame`, with
// their pixels and confidences (1 measured, 0.5 inferred such as an elbow at a
// straight arm's midpoint, lower for guesses such as a hand hidden in front of the
// body, 0 not found).
// REQUIRES nothing of the inputs; errors:
//   InvalidArgument  mask and frame differ in size, or the frame is empty;
//   NotFound         the mask holds no body (too few pixels, no torso, no depth).
Result<Skeleton> MorphologicalSkeleton(const DepthFrame& frame, const Mask& mask,
                                       const SkeletonOptions& options = {});

}  // namespace depthcap
