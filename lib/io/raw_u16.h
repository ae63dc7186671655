// Raw depth frames: little-endian uint16 millimetres, row-major, no header (the
// Kinect frames in ../shared/data/kinect-raw-640x480 are 640 x 480).
#pragma once

#include <string>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"

namespace depthcap {

// Reads one frame; the file must hold exactly width*height*2 bytes. The frame gets
// Intrinsics::KinectV1(width, height).
Result<DepthFrame> ReadRawU16(const std::string& path, int width = 640, int height = 480);

}  // namespace depthcap
