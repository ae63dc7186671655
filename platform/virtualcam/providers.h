// FrameProviders of the virtual camera, one factory per family of sources.
#pragma once

#include <memory>

#include "platform/virtualcam/frame_provider.h"

namespace depthcap::virtualcam {

// msr (a .mat through lib/io's ReadRecording) and raw (a folder of .u16 frames).
Result<std::unique_ptr<FrameProvider>> OpenRecordingProvider(const VirtualCameraSpec& spec);

// synthetic (a procedural motion) and bvh (a motion-capture file), rendered by
// lib/performer into a room drawn from the seed.
Result<std::unique_ptr<FrameProvider>> OpenPerformerProvider(const VirtualCameraSpec& spec);

}  // namespace depthcap::virtualcam
