// Internal to lib/skeleton: the constants of MorphologicalSkeleton
// (morphological_skeleton.h) that were measured on recordings, not chosen per
// installation. Defaults are the measured values; change one only with
// `depthcap eval-skeleton` before and after (docs/accuracy.md).
// SkeletonOptions::tuning holds them.
#pragma once

namespace depthcap {

struct SkeletonTuning {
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
  // Window radius for a joint's depth, pixels at 320x240 (scaled with the width).
  int depth_window_radius = 2;
  // The torso joint (the spine) lies deeper than the body surface: the torso's median
  // surface depth is this much nearer than MSR's spine joint (measured: -132 mm on s03
  // and s06).
  float torso_depth_offset_mm = 120.0f;
};

}  // namespace depthcap
