// A fakenect dump of the synthetic performer (lib/performer) for the driver tests,
// with the performer's own depth of every frame kept to compare against.
#pragma once

#include <string>
#include <vector>

#include "lib/core/depth_frame.h"

namespace depthcap::testing {

struct PerformerDump {
  std::string dir;                // a fresh temp folder holding the dump
  std::vector<DepthFrame> depth;  // frame k as the performer rendered it, mm
};

// `frames` frames of high_wave at `fps`, 2500 mm away, 640x480, written with
// FakenectDumpWriter's defaults otherwise.
PerformerDump MakePerformerDump(const std::string& name, int frames, double fps);

// Pixels of `got` further from `expected` than the 11-bit quantisation allows at
// that depth (where the writer can represent the depth), or not 0 where it cannot.
struct DepthComparison {
  long violations = 0;
  long compared = 0;     // pixels with a representable depth
  int max_error_mm = 0;  // over those
  double mean_error_mm = 0;
  std::string first_violation;  // "pixel (u, v): got G mm, expected E mm", for messages
};
DepthComparison CompareDepth(const DepthFrame& got, const DepthFrame& expected);

}  // namespace depthcap::testing
