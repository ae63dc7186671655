#include "lib/enroll/msr_source.h"

namespace depthcap {
namespace {

class MsrSource : public EnrollmentSource {
 public:
  MsrSource(DepthSequence depth, std::vector<MsrSkeleton> skeletons)
      : depth_(std::move(depth)), skeletons_(std::move(skeletons)) {}
  double fps() const override { return depth_.fps; }
  size_t frame_count() const override { return depth_.frames.size(); }
  Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) override {
    if (next_ >= depth_.frames.size()) return false;
    *frame = std::move(depth_.frames[next_]);
    *truth = MsrToSkeleton(skeletons_[next_], frame->intrinsics);
    ++next_;
    return true;
  }

 private:
  DepthSequence depth_;
  std::vector<MsrSkeleton> skeletons_;
  size_t next_ = 0;
};

}  // namespace

Result<std::unique_ptr<EnrollmentSource>> OpenMsrSource(const std::string& depth_path,
                                                        const std::string& skeleton_path) {
  Result<DepthSequence> depth = ReadMsrDepth(depth_path);
  if (!depth.ok()) return depth.status();
  Result<std::vector<MsrSkeleton>> skeletons = ReadMsrSkeletons(skeleton_path);
  if (!skeletons.ok()) return skeletons.status();
  if (skeletons->size() != depth->frames.size()) {
    return Status::Corruption(skeleton_path + ": " + std::to_string(skeletons->size()) + " skeletons for " +
                              std::to_string(depth->frames.size()) + " depth frames in " + depth_path);
  }
  return std::unique_ptr<EnrollmentSource>(new MsrSource(std::move(*depth), std::move(*skeletons)));
}

MotionLabel MsrLabel(const MsrSequence& seq) {
  MotionLabel label;
  label.name = seq.name();
  label.action = MsrActionName(seq.action);
  label.source = "msr-action3d/" + seq.name();
  return label;
}

}  // namespace depthcap
