// Opens any recording file lib/ can read, by what it is:
//   *.mat            MSR Action3D depth sequence
//   *.u16            one raw frame: 640x480, or 320x240 when the file holds 153600 bytes
//   a folder         its *.u16 frames in name order, as a sequence at 30 fps
// (OpenNI2 .oni files and devices are read in platform/, through OpenNI2.)
#pragma once

#include <string>

#include "lib/core/status.h"
#include "lib/io/depth_sequence.h"

namespace depthcap {

Result<DepthSequence> ReadRecording(const std::string& path);

}  // namespace depthcap
