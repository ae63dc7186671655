#include "platform/openni/enroll_source.h"

#include "platform/openni/frame_source.h"

namespace depthcap {
namespace {

class OpenNiEnrollmentSource : public EnrollmentSource {
 public:
  OpenNiEnrollmentSource(std::unique_ptr<OpenNiFrameSource> source, int limit)
      : source_(std::move(source)), limit_(limit) {}

  double fps() const override { return source_->info().fps; }
  size_t frame_count() const override { return static_cast<size_t>(limit_); }

  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    if (delivered_ >= limit_ || source_->finished()) return false;
    Result<DepthFrame> next = source_->Next();
    if (!next.ok()) {
      if (source_->finished()) return false;
      return next.status();
    }
    *frame = std::move(*next);
    truth->reset();
    ++delivered_;
    return true;
  }

 private:
  std::unique_ptr<OpenNiFrameSource> source_;
  int limit_;
  int delivered_ = 0;
};

}  // namespace

Result<std::unique_ptr<EnrollmentSource>> OpenOpenNiEnrollmentSource(const std::string& uri, int max_frames) {
  if (max_frames < 0) return Status::InvalidArgument(uri + ": a negative frame count");
  Result<std::unique_ptr<OpenNiFrameSource>> source = OpenNiFrameSource::Open(uri);
  if (!source.ok()) return source.status();
  const int known = (*source)->info().frame_count;
  if (known == 0 && max_frames == 0) {
    return Status::InvalidArgument(uri + ": a live source has no end; say how many frames to enroll (--frames N)");
  }
  const int limit = known == 0 ? max_frames : (max_frames == 0 ? known : std::min(known, max_frames));
  return std::unique_ptr<EnrollmentSource>(new OpenNiEnrollmentSource(std::move(*source), limit));
}

}  // namespace depthcap
