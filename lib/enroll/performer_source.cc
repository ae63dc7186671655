#include "lib/enroll/performer_source.h"

#include <cmath>

#include "lib/performer/motion.h"

namespace depthcap {
namespace {

class SyntheticSource : public EnrollmentSource {
 public:
  SyntheticSource(const SyntheticRecording& r, MotionClip clip)
      : r_(r),
        clip_(std::move(clip)),
        renderer_(RandomRoom(r.seed, r.placement.x_mm, r.placement.z_mm), r.width, r.height),
        frames_(r.frames > 0 ? r.frames : static_cast<size_t>(std::max(1.0, std::round(clip_.duration_s * r.fps)))) {
    clip_.body = r.body;
  }

  double fps() const override { return r_.fps; }
  size_t frame_count() const override { return frames_; }

  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    if (next_ >= frames_) return false;
    const double t = static_cast<double>(next_) / r_.fps;
    PerformerFrame f = renderer_.Render(clip_.body, SampleMotion(clip_, t), r_.placement, FrameSeed(r_.seed, next_));
    f.frame.frame_number = next_;
    f.frame.capture_time_us = static_cast<int64_t>(std::llround(t * 1e6));
    *frame = std::move(f.frame);
    *truth = f.truth;
    ++next_;
    return true;
  }

 private:
  SyntheticRecording r_;
  MotionClip clip_;
  PerformerRenderer renderer_;
  size_t frames_;
  size_t next_ = 0;
};

}  // namespace

Result<std::unique_ptr<EnrollmentSource>> OpenSyntheticSource(const SyntheticRecording& r) {
  if (r.width < 16 || r.height < 16 || r.width > 4095 || r.height > 4095) {
    return Status::InvalidArgument("synthetic recording: frame size " + std::to_string(r.width) + "x" +
                                   std::to_string(r.height) + " is outside 16..4095 pixels");
  }
  if (!(r.fps > 0 && r.fps <= 240)) {
    return Status::InvalidArgument("synthetic recording: fps " + std::to_string(r.fps) + " is outside (0, 240]");
  }
  if (!(r.body.height_mm >= 800 && r.body.height_mm <= 2500)) {
    return Status::InvalidArgument("synthetic recording: height " + std::to_string(r.body.height_mm) +
                                   " mm is outside 800..2500 mm");
  }
  Result<MotionClip> clip = ProceduralMotion(r.motion);
  if (!clip.ok()) return clip.status();
  return std::unique_ptr<EnrollmentSource>(new SyntheticSource(r, std::move(*clip)));
}

MotionLabel SyntheticLabel(const SyntheticRecording& r) {
  const std::string height = std::to_string(static_cast<long>(std::lround(r.body.height_mm)));
  MotionLabel label;
  label.name = r.motion + "-h" + height + "-s" + std::to_string(r.seed);
  label.action = r.motion;
  label.source = "synthetic/" + r.motion + "?height=" + height + "&seed=" + std::to_string(r.seed);
  return label;
}

}  // namespace depthcap
