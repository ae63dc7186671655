// A whole OpenNI2 recording read into memory: an .oni file played stepped (every
// frame once, deterministic), or the first frames of any other OpenNI2 source.
#pragma once

#include <string>

#include "lib/core/status.h"
#include "lib/io/depth_sequence.h"

namespace depthcap {

// True for what this reader takes rather than lib/io: "*.oni" and
// "depthcap-virtual://..." URIs.
bool IsOpenNiRecording(const std::string& path);

// Reads up to `max_frames` frames (an .oni: all of them when 0). InvalidArgument
// for an endless source with max_frames 0; the frame source's errors otherwise.
Result<DepthSequence> ReadOpenNiRecording(const std::string& path, int max_frames = 0);

}  // namespace depthcap
