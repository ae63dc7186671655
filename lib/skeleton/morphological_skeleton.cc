#include "lib/skeleton/morphological_skeleton.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "lib/skeleton/body_image.h"
#include "lib/skeleton/forward_hand.h"
#include "lib/skeleton/joint_depth.h"
#include "lib/skeleton/limbs.h"
#include "lib/skeleton/torso.h"

namespace depthcap {
namespace {

using skeleton_internal::FindHead;
using skeleton_internal::FindLimbs;
using skeleton_internal::FindTorso;
using skeleton_internal::HeadEstimate;
using skeleton_internal::LimbJoints;
using skeleton_internal::Limbs;
using skeleton_internal::Torso;

Status CheckInputs(const DepthFrame& frame, const Mask& mask) {
  if (frame.empty()) return Status::InvalidArgument("skeleton: the depth frame is empty");
  if (mask.width != frame.width || mask.height != frame.height) {
    return Status::InvalidArgument("skeleton: mask is " + std::to_string(mask.width) + "x" +
                                   std::to_string(mask.height) + ", frame is " + std::to_string(frame.width) + "x" +
                                   std::to_string(frame.height));
  }
  if (frame.depth_mm.size() != frame.index(0, frame.height) || mask.data.size() != mask.index(0, mask.height)) {
    return Status::InvalidArgument("skeleton: frame or mask holds fewer samples than its size");
  }
  return Status::Ok();
}

int MinBodyPixels(const DepthFrame& frame, const SkeletonOptions& options) {
  const double area_scale = frame.width * static_cast<double>(frame.height) / (320.0 * 240.0);
  return std::max(1, static_cast<int>(options.min_body_pixels * area_scale));
}

void Put(Skeleton* s, Joint j, Point2 pixel, float confidence) {
  (*s)[j].pixel = pixel;
  (*s)[j].confidence = confidence;
}

void PutLimb(Skeleton* s, Joint middle, Joint end, const LimbJoints& limb) {
  Put(s, middle, limb.middle, limb.middle_confidence);
  Put(s, end, limb.end, limb.end_confidence);
}

Skeleton JointPixels(const Torso& t, const HeadEstimate& head, const Limbs& limbs) {
  Skeleton s;
  Put(&s, Joint::kHead, head.pixel, head.confidence);
  Put(&s, Joint::kNeck, t.neck, 1.0f);
  Put(&s, Joint::kTorso, t.centre, 1.0f);
  Put(&s, Joint::kLeftShoulder, t.left_shoulder, 1.0f);
  Put(&s, Joint::kRightShoulder, t.right_shoulder, 1.0f);
  Put(&s, Joint::kLeftHip, t.left_hip, 1.0f);
  Put(&s, Joint::kRightHip, t.right_hip, 1.0f);
  PutLimb(&s, Joint::kLeftElbow, Joint::kLeftHand, limbs.left_arm);
  PutLimb(&s, Joint::kRightElbow, Joint::kRightHand, limbs.right_arm);
  PutLimb(&s, Joint::kLeftKnee, Joint::kLeftFoot, limbs.left_leg);
  PutLimb(&s, Joint::kRightKnee, Joint::kRightFoot, limbs.right_leg);
  return s;
}

// The elbow of an arm reaching toward the camera: halfway between the shoulder and
// the hand in 3D (its pixel's surface depth is the torso's, behind the arm).
void PlaceForwardElbow(Joint shoulder, Joint elbow, Joint hand, const Intrinsics& k, Skeleton* s) {
  const Point3 a = (*s)[shoulder].position, b = (*s)[hand].position;
  JointState& e = (*s)[elbow];
  e.position = {(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
  if (e.position.z > 0) e.pixel = Project(k, e.position);
}

// Lifts every joint to 3D. The torso joint takes the median depth of the whole torso
// (hands held in front of it would pull a local window toward the camera); a joint
// with no depth near it takes the torso's too.
Status LiftTo3D(const DepthFrame& frame, const cv::Mat& body, float torso_z, const SkeletonOptions& options,
                Skeleton* s) {
  const int radius =
      std::max(1, static_cast<int>(std::lround(options.tuning.depth_window_radius * frame.width / 320.0)));
  for (JointState& j : s->joints) {
    float z = &j == &(*s)[Joint::kTorso] ? torso_z : skeleton_internal::RobustDepthAt(frame, body, j.pixel, radius);
    if (z <= 0) {
      z = torso_z;
      j.confidence = std::min(j.confidence, 0.2f);
    }
    const float torso_extra = &j == &(*s)[Joint::kTorso] ? options.tuning.torso_depth_offset_mm : 0.0f;
    const float offset = options.joint_depth_offset_mm + torso_extra;
    j.position = Unproject(frame.intrinsics, j.pixel.u, j.pixel.v, z + offset);
  }
  return Status::Ok();
}

}  // namespace

Result<Skeleton> MorphologicalSkeleton(const DepthFrame& frame, const Mask& mask, const SkeletonOptions& options) {
  DEPTHCAP_RETURN_IF_ERROR(CheckInputs(frame, mask));
  const cv::Mat body = skeleton_internal::LargestComponent(skeleton_internal::ToImage(mask));
  const int pixels = cv::countNonZero(body);
  if (pixels < MinBodyPixels(frame, options)) {
    return Status::NotFound("skeleton: the mask's largest piece has " + std::to_string(pixels) +
                            " pixels, too few for a body");
  }
  Result<Torso> torso = FindTorso(body, options.tuning);
  if (!torso.ok()) return torso.status();
  const float torso_z = skeleton_internal::MedianDepthOf(frame, torso->region);
  if (torso_z <= 0) return Status::NotFound("skeleton: no depth reading on the torso");
  const HeadEstimate head = FindHead(body, *torso);
  const int min_area = skeleton_internal::MinLimbArea(pixels, options.tuning);
  Limbs limbs = FindLimbs(body, *torso, min_area, options.tuning);
  const skeleton_internal::ForwardArms forward = skeleton_internal::TakeForwardHands(
      skeleton_internal::FindForwardBlobs(frame, body, *torso, torso_z, min_area, options), options, &limbs);
  Skeleton skeleton = JointPixels(*torso, head, limbs);
  DEPTHCAP_RETURN_IF_ERROR(LiftTo3D(frame, body, torso_z, options, &skeleton));
  const Intrinsics& k = frame.intrinsics;
  if (forward.left) PlaceForwardElbow(Joint::kLeftShoulder, Joint::kLeftElbow, Joint::kLeftHand, k, &skeleton);
  if (forward.right) PlaceForwardElbow(Joint::kRightShoulder, Joint::kRightElbow, Joint::kRightHand, k, &skeleton);
  return skeleton;
}

}  // namespace depthcap
