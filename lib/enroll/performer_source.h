// The synthetic performer as an EnrollmentSource: a procedural motion rendered into a
// generated room (lib/performer, lib/synth), with its exact ground-truth skeleton.
// This is how the project builds its own demo database with no camera and no files.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "lib/enroll/enroll.h"
#include "lib/performer/body.h"
#include "lib/performer/render.h"

namespace depthcap {

struct SyntheticRecording {
  std::string motion;   // a name from MotionNames() (lib/performer/motion.h)
  BodyShape body;       // the performer's height and girth
  Placement placement;  // where they stand, mm
  int width = 320;      // frame size, pixels
  int height = 240;
  double fps = 30;    // frames per second
  size_t frames = 0;  // 0 = one loop of the motion
  uint32_t seed = 1;  // room layout and sensor noise
};

// NotFound for an unknown motion name; InvalidArgument for a bad size, fps or height.
Result<std::unique_ptr<EnrollmentSource>> OpenSyntheticSource(const SyntheticRecording& recording);

// Label: name "<motion>-h<height>-s<seed>", action "<motion>", source
// "synthetic/<motion>?height=<mm>&seed=<seed>".
MotionLabel SyntheticLabel(const SyntheticRecording& recording);

}  // namespace depthcap
