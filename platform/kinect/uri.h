// The Kinect v1 driver's URIs: freenect://N, the N-th Kinect libfreenect lists
// (0-based, in libfreenect's USB order).
//
// Thread-safety: pure functions.
#pragma once

#include <string>

#include "lib/core/status.h"

namespace depthcap::kinect {

inline constexpr const char* kScheme = "freenect://";

// "freenect://N".
std::string KinectUri(int index);

// True when `uri` starts with freenect:// (it may still be invalid).
bool IsKinectUri(const std::string& uri);

// The device index of freenect://N; InvalidArgument naming the URI for anything else
// (no number, a sign, trailing text, more than 3 digits).
Result<int> ParseKinectUri(const std::string& uri);

}  // namespace depthcap::kinect
