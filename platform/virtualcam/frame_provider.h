// What a virtual camera plays: a finite loop of depth frames at a fixed rate, from a
// recording read through lib/io or rendered by the synthetic performer.
//
// Frames are numbered 0..frame_count()-1 within one pass; a looping camera plays them
// again and again. Rendered sources make frame i on demand (deterministic for the
// seed); recordings are read whole at open.
// Thread-safety: Frame() is const and may be called from any thread.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"
#include "platform/virtualcam/uri.h"

namespace depthcap::virtualcam {

class FrameProvider {
 public:
  virtual ~FrameProvider() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual double fps() const = 0;          // frames per second, > 0
  virtual size_t frame_count() const = 0;  // frames in one pass, > 0
  virtual const Intrinsics& intrinsics() const = 0;
  virtual std::string description() const = 0;  // for the device name, e.g. "msr a01_s01_e01"
  // Frame i of the pass (depth in mm); REQUIRES: i < frame_count().
  virtual DepthFrame Frame(size_t i) const = 0;
};

// Opens what `spec` names: reads the recording, or builds the performer and its room.
// NotFound / Corruption / InvalidArgument (from lib/io or lib/performer) naming the
// file, or an unknown motion listing the known ones.
Result<std::unique_ptr<FrameProvider>> OpenFrameProvider(const VirtualCameraSpec& spec);

}  // namespace depthcap::virtualcam
