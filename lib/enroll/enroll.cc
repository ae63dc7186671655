#include "lib/enroll/enroll.h"

#include "lib/descriptor/projection.h"
#include "lib/match/features.h"
#include "lib/segment/background.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/live_skeleton.h"
#include "lib/skeleton/morphological_skeleton.h"

namespace depthcap {
namespace {

// The frame's skeleton: the source's ground truth, or a skeleton of the segmented
// person.
Result<Skeleton> FrameSkeleton(const DepthFrame& frame, const Mask& person, const std::optional<Skeleton>& truth,
                               const EnrollOptions& options) {
  const SkeletonSource source = options.skeleton;
  if (source == SkeletonSource::kMorphological) return MorphologicalSkeleton(frame, person);
  if (source == SkeletonSource::kEstimated) {
    return LiveSkeleton(frame, person, options.joint_model, {}, options.joint_inference);
  }
  if (!truth.has_value()) {
    return Status::InvalidArgument("frame " + std::to_string(frame.frame_number) +
                                   " has no ground-truth skeleton (this source needs --skeleton morph)");
  }
  return *truth;
}

}  // namespace

Result<Motion> EnrollMotion(EnrollmentSource& source, const MotionLabel& label, const EnrollOptions& options,
                            EnrollStats* stats) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateDescriptorParams(options.params));
  if (options.skeleton == SkeletonSource::kEstimated && options.joint_model == nullptr) {
    return Status::InvalidArgument(
        label.name + ": --skeleton estimated needs a database with a joint model (db create --joint-model)");
  }
  EnrollStats local;
  EnrollStats& st = stats != nullptr ? *stats : local;
  Motion m;
  m.uuid = label.uuid.empty() ? NewUuid() : label.uuid;
  m.revision = label.revision;
  m.name = label.name;
  m.action = label.action;
  m.source = label.source;
  m.fps = source.fps();
  m.created_at = UtcNowIso8601();
  DepthFrame camera_frame, working, foreground;
  std::optional<Skeleton> truth;
  BackgroundModel room({options.room_frames});
  for (size_t guard = 0; guard < (size_t{1} << 31); ++guard) {
    Result<bool> more = source.Next(&camera_frame, &truth);
    if (!more.ok()) return more.status().WithContext(label.name);
    if (!*more) break;
    ++st.frames_read;
    if (options.on_frame) options.on_frame(st.frames_read, source.frame_count());
    const DepthFrame* at_work = &AtWorkingResolution(camera_frame, &working);  // as the daemon sees it
    if (room.enabled()) {
      const bool learning = room.learning();
      room.Apply(*at_work, &foreground);
      at_work = &foreground;
      if (learning) {
        ++st.room;
        continue;
      }
    }
    const DepthFrame& frame = *at_work;
    Result<Segmentation> seg = SegmentPerson(frame);
    if (!seg.ok()) {
      ++st.no_person;
      continue;
    }
    Result<Skeleton> skeleton = FrameSkeleton(frame, seg->mask, truth, options);
    if (!skeleton.ok() && options.skeleton != SkeletonSource::kGroundTruth) {
      ++st.no_person;  // no skeleton in this person's outline: the frame is not enrolled
      continue;
    }
    if (!skeleton.ok()) return skeleton.status().WithContext(label.name);
    if (options.skeleton == SkeletonSource::kGroundTruth && !HasEveryJoint(*skeleton)) {
      ++st.no_truth;  // the tracker lost the person: no pose to enroll
      continue;
    }
    Result<Descriptor> d = DescribeMask(seg->mask, options.params);
    if (!d.ok()) {
      ++st.no_outline;
      continue;
    }
    MotionFrame f;
    f.frame_index = static_cast<uint32_t>(frame.frame_number);
    f.descriptor = std::move(*d);
    f.skeleton = *skeleton;
    f.stats = ToStoredStats(seg->stats);
    // The live skeleton the matcher's features of this frame are built from (features.h).
    const bool pose_is_live = options.skeleton == (options.joint_model != nullptr ? SkeletonSource::kEstimated
                                                                                  : SkeletonSource::kMorphological);
    Result<Skeleton> live =
        pose_is_live ? skeleton : LiveSkeleton(frame, seg->mask, options.joint_model, {}, options.joint_inference);
    f.has_live = live.ok();
    if (live.ok()) f.live = *live;
    // The side and top projection descriptors, as the live pipeline computes them;
    // none (empty) when the person gives no usable projection.
    Result<Descriptor> projection = DescribeProjections(frame, seg->mask, ProjectionParams{}, kProjectionDescriptor);
    if (projection.ok()) f.projection = std::move(projection->values);
    m.frames.push_back(std::move(f));
  }
  if (m.frames.empty()) return Status::NotFound(label.name + ": no frame with a person to enroll");
  m.content_hash = ContentHash(m.frames);
  return m;
}

}  // namespace depthcap
