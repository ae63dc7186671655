// OpenNiFrameSource: depth frames from anything OpenNI2 opens: the first device (an
// empty URI), a device URI (a Kinect v1 through libfreenect's driver, an Xtion
// through PS1080), an .oni file, or the virtual camera (depthcap-virtual://...).
//
// Frames come as DepthFrame: depth in mm (DEPTH_1_MM; DEPTH_100_UM is converted),
// intrinsics from the stream's field of view (principal point at the image centre),
// capture time = the frame's OpenNI2 timestamp (us), frame number = its frameIndex.
//
// .oni files play either stepped (deterministic: each Next() is exactly the next
// frame) or in real time (the newest frame, as from a camera). A source with a known
// length (an .oni without repeat, a virtual camera with loop=0) ends after its last
// frame.
//
// Next() waits with OpenNI::waitForAnyStream and a time-out, never a bare blocking
// read. Thread-safety: one thread at a time.
#pragma once

#include <memory>
#include <string>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"

namespace openni {
class VideoStream;
class Device;
}  // namespace openni

namespace depthcap {

enum class OniPlayback { kStepped, kRealTime };

struct FrameSourceOptions {
  OniPlayback playback = OniPlayback::kStepped;  // .oni files only
  bool repeat = false;                           // .oni files only: start over at the end
  int timeout_ms = 3000;                         // longest wait for one frame
};

struct FrameSourceInfo {
  std::string uri;   // as OpenNI2 reports it
  std::string name;  // device name
  std::string vendor;
  int width = 0, height = 0;  // pixels
  double fps = 0;
  bool is_file = false;  // an .oni played back
  int frame_count = 0;   // frames before the end; 0 = endless or unknown
};

class OpenNiFrameSource {
 public:
  // Opens the device and creates its depth stream (not started: a Recorder may
  // attach first). NotFound for a missing file or no device, InvalidArgument for a
  // bad virtual-camera URI, with OpenNI2's own explanation.
  static Result<std::unique_ptr<OpenNiFrameSource>> Open(const std::string& uri,
                                                         const FrameSourceOptions& options = {});
  ~OpenNiFrameSource();

  const FrameSourceInfo& info() const;

  // Starts the depth stream; Next() starts it when needed.
  Status Start();
  void Stop();

  // The next frame. NotFound "end of stream" once a finite source is done (see
  // finished()); IOError when no frame arrives within timeout_ms.
  Result<DepthFrame> Next();
  bool finished() const;

  // For attaching an openni::Recorder; valid while this source lives.
  openni::VideoStream& stream();
  openni::Device& device();

  struct Impl;

 private:
  explicit OpenNiFrameSource(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace depthcap
