#include "platform/openni/oni_recording.h"

#include <algorithm>

#include "platform/openni/frame_source.h"

namespace depthcap {

bool IsOpenNiRecording(const std::string& path) {
  const std::string oni = ".oni";
  return path.rfind("depthcap-virtual://", 0) == 0 ||
         (path.size() > oni.size() && path.compare(path.size() - oni.size(), oni.size(), oni) == 0);
}

Result<DepthSequence> ReadOpenNiRecording(const std::string& path, int max_frames) {
  Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(path);
  if (!source.ok()) return source.status();
  const int known = (*source)->info().frame_count;
  if (known == 0 && max_frames <= 0) {
    return Status::InvalidArgument(path + ": an endless source; say how many frames to read");
  }
  const int limit = known == 0 ? max_frames : (max_frames > 0 ? std::min(known, max_frames) : known);
  DepthSequence seq;
  seq.source = path;
  seq.fps = (*source)->info().fps;
  for (int i = 0; i < limit && !(*source)->finished(); ++i) {
    Result<DepthFrame> frame = (*source)->Next();
    if (!frame.ok()) {
      if ((*source)->finished()) break;
      return frame.status();
    }
    seq.frames.push_back(std::move(*frame));
  }
  if (seq.frames.empty()) return Status::NotFound(path + ": no frame");
  return seq;
}

}  // namespace depthcap
