// A BVH clip as a Motion of the synthetic performer: its joints mapped onto our 15,
// in millimetres, in the body frame (lib/performer/body.h), facing the camera.
// Thread-safety: pure functions.
#pragma once

#include <string>

#include "lib/core/status.h"
#include "lib/performer/bvh.h"
#include "lib/performer/motion.h"

namespace depthcap {

struct BvhImportOptions {
  double height_mm = 0;     // rescale the performer to this height; 0 = as captured
  bool keep_travel = true;  // keep the root's walk across the floor (centred); false = in place
};

// Millimetres per file unit, chosen from mm, cm, inch, the CMU unit (1/0.45 inch) and
// metre as the one that makes the rest pose's height nearest 1.7 m.
double DetectBvhUnitMm(const BvhClip& clip);

// Rest-pose height (highest minus lowest point, joints and end sites), file units.
double BvhRestHeight(const BvhClip& clip);

// Joint mapping by name, ignoring case, '_', ' ' and a "prefix:" (e.g. "mixamorig:"):
//   head: Head (centred between it and its End Site); neck: Neck, Neck1, LowerNeck;
//   l_shoulder: LeftArm, LeftUpperArm, LeftShoulder; l_elbow: LeftForeArm,
//   LeftLowerArm, LeftElbow; l_hand: LeftHand, LeftWrist; l_hip: LeftUpLeg,
//   LeftUpperLeg, LeftThigh, LeftHip; l_knee: LeftLeg, LeftLowerLeg, LeftShin,
//   LeftKnee; l_foot: LeftFoot, LeftAnkle; right side alike; short forms (LShoulder...).
//   torso: a joint named Torso, else 52% of the way from the hips' midpoint to the
//   neck, where the body model has it (BVH spine joints sit at different heights from
//   file to file).
// The person is turned so that, on average over the clip, the hips face the camera;
// the lowest point of the clip is the floor. NotSupported naming the file and the
// joint when one of the 15 has no match.
Result<Motion> MotionFromBvh(const BvhClip& clip, const BvhImportOptions& options);

}  // namespace depthcap
