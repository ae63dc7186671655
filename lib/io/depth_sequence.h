// DepthSequence: the frames of one recording, read whole into memory.
#pragma once

#include <string>
#include <vector>

#include "lib/core/depth_frame.h"

namespace depthcap {

struct DepthSequence {
  std::string source;  // the file or folder it was read from, for messages
  double fps = 0;      // frames per second of the recording
  std::vector<DepthFrame> frames;
};

}  // namespace depthcap
