// depthcap eval-skeleton: the morphological skeleton against MSR Action3D's ground
// truth, per joint, over every frame of every (selected) sequence.
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/io/msr_action3d.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

struct JointTally {
  double sum_mm = 0;    // 3D distance to the truth
  double sum_px = 0;    // image distance to the truth
  double sum_dz = 0;    // ours minus truth along Z, mm (signed)
  double sum_du = 0;    // ours minus truth in the image, pixels (signed)
  double sum_dv = 0;
  long count = 0;
};

struct Tally {
  std::array<JointTally, kJointCount> joints{};
  long frames = 0;      // frames with a ground-truth skeleton
  long failed = 0;      // of those, frames where the skeleton failed
};

void AddFrame(const Skeleton& ours, const Skeleton& truth, Tally* t) {
  for (size_t j = 0; j < kJointCount; ++j) {
    const JointState& a = ours.joints[j];
    const JointState& b = truth.joints[j];
    if (a.confidence <= 0 || b.confidence <= 0) continue;
    JointTally& jt = t->joints[j];
    jt.sum_mm += std::sqrt(std::pow(a.position.x - b.position.x, 2) + std::pow(a.position.y - b.position.y, 2) +
                           std::pow(a.position.z - b.position.z, 2));
    jt.sum_px += std::hypot(a.pixel.u - b.pixel.u, a.pixel.v - b.pixel.v);
    jt.sum_dz += a.position.z - b.position.z;
    jt.sum_du += a.pixel.u - b.pixel.u;
    jt.sum_dv += a.pixel.v - b.pixel.v;
    ++jt.count;
  }
}

bool HasTruth(const Skeleton& truth) {
  return truth[Joint::kTorso].confidence > 0 && truth[Joint::kHead].confidence > 0;
}

// Adds one sequence; false (reported) when it cannot be read.
bool EvaluateSequence(const MsrSequence& seq, const SkeletonOptions& options, Tally* t) {
  Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(seq.skeleton_path);
  for (const Status& s : {depth.status(), truth.status()}) {
    if (!s.ok()) std::fprintf(stderr, "depthcap eval-skeleton: %s\n", s.ToString().c_str());
  }
  if (!depth.ok() || !truth.ok()) return false;
  const size_t frames = std::min(depth->frames.size(), truth->size());
  for (size_t i = 0; i < frames; ++i) {
    const DepthFrame& frame = depth->frames[i];
    const Skeleton gt = MsrToSkeleton((*truth)[i], frame.intrinsics);
    if (!HasTruth(gt)) continue;
    ++t->frames;
    const Result<Segmentation> person = SegmentPerson(frame);
    const Result<Skeleton> ours =
        person.ok() ? MorphologicalSkeleton(frame, person->mask, options) : Result<Skeleton>(person.status());
    if (!ours.ok()) {
      ++t->failed;
      continue;
    }
    AddFrame(*ours, gt, t);
  }
  return true;
}

void PrintTable(const Tally& t) {
  std::printf("%-11s %9s %8s %7s %7s %8s %7s\n", "joint", "error_mm", "error_px", "du_px", "dv_px", "dz_mm",
              "found");
  double sum = 0;
  long count = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    const JointTally& jt = t.joints[j];
    const double n = jt.count > 0 ? static_cast<double>(jt.count) : 1.0;
    const double scored = static_cast<double>(t.frames - t.failed);
    std::printf("%-11s %9.1f %8.2f %7.2f %7.2f %8.1f %6.1f%%\n",
                std::string(JointName(static_cast<Joint>(j))).c_str(), jt.sum_mm / n, jt.sum_px / n,
                jt.sum_du / n, jt.sum_dv / n, jt.sum_dz / n, scored > 0 ? 100.0 * static_cast<double>(jt.count) / scored : 0.0);
    sum += jt.sum_mm;
    count += jt.count;
  }
  const double failed_share = t.frames > 0 ? 100.0 * static_cast<double>(t.failed) / static_cast<double>(t.frames) : 0;
  std::printf("skeleton failed on %ld of %ld frames (%.2f%%)\n", t.failed, t.frames, failed_share);
  std::printf("mean joint error: %.1f mm over %ld frames\n", count > 0 ? sum / static_cast<double>(count) : 0.0,
              t.frames - t.failed);
}

int RunEvalSkeleton(const std::vector<std::string>& args) {
  ArgParser p("eval-skeleton", args);
  const std::string data = p.Option("--data", "");
  const std::string subjects_text = p.Option("--subjects", "");
  const long limit = p.IntOption("--limit", 0);
  SkeletonOptions options;
  options.joint_depth_offset_mm =
      static_cast<float>(p.DoubleOption("--depth-offset", options.joint_depth_offset_mm));
  std::set<int> subjects;
  if (!ParseNumberList(subjects_text, 1, 99, &subjects)) p.Error("--subjects: expected numbers like 1,2,3");
  if (data.empty()) p.Error("--data DIR is required");
  if (!p.Finish(0, 0)) return 2;
  Result<std::vector<MsrSequence>> listed = ListMsrSequences(data, subjects);
  if (!listed.ok()) {
    std::fprintf(stderr, "depthcap eval-skeleton: %s\n", listed.status().ToString().c_str());
    return 1;
  }
  std::vector<MsrSequence> chosen = std::move(*listed);
  if (limit > 0 && chosen.size() > static_cast<size_t>(limit)) chosen.resize(static_cast<size_t>(limit));
  Tally tally;
  Progress progress("eval-skeleton", chosen.size());
  for (size_t i = 0; i < chosen.size(); ++i) {
    progress.Update(i, chosen[i].name());
    EvaluateSequence(chosen[i], options, &tally);
  }
  progress.Finish();
  PrintTable(tally);
  return tally.frames > 0 ? 0 : 1;
}

const CommandRegistration kEvalSkeleton{
    "eval-skeleton", "--data DIR [--subjects 1,2,...] [--limit N] [--depth-offset MM]",
    "morphological skeleton vs MSR Action3D ground truth: per-joint error in mm", RunEvalSkeleton};

}  // namespace
}  // namespace depthcap::app
