// The OpenNI2 frame source (platform/openni) as a CaptureSource: any URI (a camera,
// an .oni file, the virtual camera). OpenNI2 stays initialised between reconnections
// (one OpenNiRuntime for the opener's lifetime).
// Thread-safety: the opener and its sources are used on the capture thread only.
#pragma once

#include <string>

#include "app/depthcapd/capture.h"
#include "platform/openni/frame_source.h"

namespace depthcap::daemon {

SourceOpener OpenNiOpener(const std::string& uri, const FrameSourceOptions& options);

}  // namespace depthcap::daemon
