#include "app/depthcap/eval/tally.h"

#include <cmath>

#include "lib/pose/point_math.h"

namespace depthcap::app {
namespace {

constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);

using pose_math::Distance;
using pose_math::Sub;

}  // namespace

void PoseTally::Add(const Skeleton& out, const Skeleton& truth) {
  if (!HasEveryJoint(truth)) {
    ++unscored;
    return;
  }
  const Point3 ro = out[Joint::kTorso].position, rt = truth[Joint::kTorso].position;
  double abs_frame = 0, root_frame = 0;
  int n_root = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 a = out.joints[j].position, b = truth.joints[j].position;
    abs_frame += Distance(a, b);
    if (j == kRoot) continue;
    const double e = Distance(Sub(a, ro), Sub(b, rt));
    root_frame += e;
    ++n_root;
    joint_sum[j] += e;
    ++joint_count[j];
    pck += e <= 100.0;
    ++joints;
  }
  abs_sum += abs_frame / kJointCount;
  root_sum += root_frame / n_root;
  right += root_frame / n_root <= 150.0;
  frame_errors.push_back(static_cast<float>(root_frame / n_root));
  ++frames;
}

void PoseTally::Merge(const PoseTally& o) {
  abs_sum += o.abs_sum, root_sum += o.root_sum;
  frames += o.frames, right += o.right, joints += o.joints, pck += o.pck, unscored += o.unscored;
  for (size_t j = 0; j < kJointCount; ++j) joint_sum[j] += o.joint_sum[j], joint_count[j] += o.joint_count[j];
  frame_errors.insert(frame_errors.end(), o.frame_errors.begin(), o.frame_errors.end());
}

}  // namespace depthcap::app
