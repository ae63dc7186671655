// Enrollment: turning one recording into a Motion for the database.
//
// A recording reaches enrollment as an EnrollmentSource: depth frames in order, each
// with the ground-truth skeleton when the source has one (MSR Action3D does; an
// OpenNI2 .oni file or a live camera will not). Per frame, at the working resolution
// (AtWorkingResolution, depth_frame.h: as the daemon's pipeline) SegmentPerson (lib/segment)
// gives the mask and the person statistics, DescribeMask the descriptor; the skeleton
// is the ground truth (SkeletonSource::kGroundTruth), the morphological skeleton
// (kMorphological, from the segmented mask) or the joint model's estimate
// (kEstimated); the live skeleton (the joint model's estimate when the options give
// one, as the daemon's live skeleton is then; else the morphological one) and the
// side/top projection descriptors (DescribeProjections with ProjectionParams{} and
// kProjectionDescriptor, lib/descriptor/projection.h) are stored beside them when
// they can be computed (MotionFrame::live, ::projection). Frames with no person, no usable
// outline, (kMorphological, kEstimated) no skeleton or (kGroundTruth) a ground truth that lacks
// joints (HasEveryJoint, skeleton.h: the tracker lost the person) are skipped
// (EnrollStats counts them); their frame numbers leave gaps.
//
// Thread-safety: one source per thread; EnrollMotion is reentrant.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/descriptor/descriptor.h"
#include "lib/forest/estimate.h"
#include "lib/forest/forest.h"
#include "lib/store/motion.h"

namespace depthcap {

class EnrollmentSource {
 public:
  virtual ~EnrollmentSource() = default;
  virtual double fps() const = 0;
  virtual size_t frame_count() const = 0;  // frames Next() will deliver; 0 when unknown
  // The next frame into *frame (and *truth, or std::nullopt). false at the end.
  virtual Result<bool> Next(DepthFrame* frame, std::optional<Skeleton>* truth) = 0;
};

enum class SkeletonSource { kGroundTruth, kMorphological, kEstimated };

struct EnrollOptions {
  DescriptorParams params;
  SkeletonSource skeleton = SkeletonSource::kGroundTruth;
  // The database's joint model (lib/store: StoredJointModel), or null: the live
  // skeleton is then the morphological one. kEstimated needs one.
  const forest::Forest* joint_model = nullptr;
  // The inference joint_model is run as: the database's (StoredJointModel::inference).
  int joint_inference = forest::kInferenceVersion;
  // Frames at the start of each source that show its room empty: learned as the room
  // and removed from every frame after (lib/segment/background.h, as the daemon's
  // [camera] learn_room_frames), and not enrolled. 0 = none.
  int room_frames = 0;
  // Called after each frame with (frames done, frames total or 0).
  std::function<void(size_t, size_t)> on_frame;
};

struct EnrollStats {
  size_t frames_read = 0;
  size_t room = 0;        // the empty room's frames learned first (room_frames)
  size_t no_person = 0;   // SegmentPerson found nobody
  size_t no_outline = 0;  // DescribeMask failed
  size_t no_truth = 0;    // kGroundTruth: the source's skeleton lacks joints (HasEveryJoint)
};

// What the database records about a motion besides its frames.
struct MotionLabel {
  std::string uuid;  // empty: a new random UUID
  int64_t revision = 1;
  std::string name;
  std::string action;
  std::string source;
};

// Reads the whole source into a Motion (content hash set, created_at now).
// InvalidArgument when kGroundTruth is asked of a frame without one or kEstimated
// without a joint model; NotFound when no
// frame had a person; errors of the source as is.
Result<Motion> EnrollMotion(EnrollmentSource& source, const MotionLabel& label, const EnrollOptions& options,
                            EnrollStats* stats = nullptr);

}  // namespace depthcap
