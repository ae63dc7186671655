// depthcap eval-skeleton: the morphological skeleton against ground truth, per joint.
//
//   --data DIR     MSR Action3D: every frame of every (selected) sequence against its
//                  skeleton3D.txt (the dataset's own skeleton tracker, not exact).
//   --synthetic    the built-in synthetic motions (lib/performer) rendered into
//                  generated rooms as a Kinect v1 sees them (lib/synth), against the
//                  renderer's exact joints; also per motion, with the frames where no
//                  person was found. Deterministic for a seed.
//   --model MODEL  with --data: the learned estimator (lib/forest, `depthcap
//                  train-pose`) beside the morphological skeleton on the same frames,
//                  root-relative as `depthcap eval` scores (app/depthcap/eval/tally.h:
//                  root = torso, p = frames within 150 mm), per joint and per subject.
// Errors are 3D distances in mm (camera frame), pixel distances in the 320x240 image.
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/eval/tally.h"
#include "app/depthcap/msr_frames.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/forest/estimate.h"
#include "lib/forest/model_bytes.h"
#include "lib/io/file_bytes.h"
#include "lib/io/msr_action3d.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "lib/synth/room.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

struct JointTally {
  double sum_mm = 0;  // 3D distance to the truth
  double sum_px = 0;  // image distance to the truth
  double sum_dz = 0;  // ours minus truth along Z, mm (signed)
  double sum_du = 0;  // ours minus truth in the image, pixels (signed)
  double sum_dv = 0;
  long count = 0;
};

struct Tally {
  std::array<JointTally, kJointCount> joints{};
  long frames = 0;               // frames with a ground-truth skeleton
  long failed = 0;               // of those, frames where the skeleton failed
  long not_found = 0;            // of the failed, frames where SegmentPerson found no person
  std::vector<double> torso_mm;  // per scored frame with a torso: its error
};

double Distance(const Point3& a, const Point3& b) {
  return std::sqrt(std::pow(a.x - b.x, 2) + std::pow(a.y - b.y, 2) + std::pow(a.z - b.z, 2));
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t h = v.size() / 2;
  return v.size() % 2 == 1 ? v[h] : (v[h - 1] + v[h]) / 2;
}

void AddFrame(const Skeleton& ours, const Skeleton& truth, Tally* t) {
  if (ours[Joint::kTorso].confidence > 0 && truth[Joint::kTorso].confidence > 0) {
    t->torso_mm.push_back(Distance(ours[Joint::kTorso].position, truth[Joint::kTorso].position));
  }
  for (size_t j = 0; j < kJointCount; ++j) {
    const JointState& a = ours.joints[j];
    const JointState& b = truth.joints[j];
    if (a.confidence <= 0 || b.confidence <= 0) continue;
    JointTally& jt = t->joints[j];
    jt.sum_mm += Distance(a.position, b.position);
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

// SegmentPerson + MorphologicalSkeleton on one frame, scored against `truth`.
void ScoreFrame(const DepthFrame& frame, const Skeleton& truth, const SkeletonOptions& options, Tally* t) {
  ++t->frames;
  const Result<Segmentation> person = SegmentPerson(frame);
  if (!person.ok()) ++t->not_found;
  const Result<Skeleton> ours =
      person.ok() ? MorphologicalSkeleton(frame, person->mask, options) : Result<Skeleton>(person.status());
  if (!ours.ok()) {
    ++t->failed;
    return;
  }
  AddFrame(*ours, truth, t);
}

// Adds one sequence; false (reported) when it cannot be read.
bool EvaluateSequence(const MsrSequence& seq, const SkeletonOptions& options, Tally* t) {
  return ForEachMsrFrame("eval-skeleton", seq, 1, [&](const DepthFrame& frame, const Skeleton& gt) {
    if (HasTruth(gt)) ScoreFrame(frame, gt, options, t);
  });
}

void PrintTable(const Tally& t) {
  std::printf("%-11s %9s %8s %7s %7s %8s %7s\n", "joint", "error_mm", "error_px", "du_px", "dv_px", "dz_mm", "found");
  double sum = 0;
  long count = 0;
  for (size_t j = 0; j < kJointCount; ++j) {
    const JointTally& jt = t.joints[j];
    const double n = jt.count > 0 ? static_cast<double>(jt.count) : 1.0;
    const double scored = static_cast<double>(t.frames - t.failed);
    std::printf("%-11s %9.1f %8.2f %7.2f %7.2f %8.1f %6.1f%%\n", std::string(JointName(static_cast<Joint>(j))).c_str(),
                jt.sum_mm / n, jt.sum_px / n, jt.sum_du / n, jt.sum_dv / n, jt.sum_dz / n,
                scored > 0 ? 100.0 * static_cast<double>(jt.count) / scored : 0.0);
    sum += jt.sum_mm;
    count += jt.count;
  }
  const double failed_share = t.frames > 0 ? 100.0 * static_cast<double>(t.failed) / static_cast<double>(t.frames) : 0;
  std::printf("skeleton failed on %ld of %ld frames (%.2f%%); person not found on %ld\n", t.failed, t.frames,
              failed_share, t.not_found);
  std::printf("median torso error: %.1f mm\n", Median(t.torso_mm));
  std::printf("mean joint error: %.1f mm over %ld frames\n", count > 0 ? sum / static_cast<double>(count) : 0.0,
              t.frames - t.failed);
}

void Merge(const Tally& from, Tally* into) {
  for (size_t j = 0; j < kJointCount; ++j) {
    JointTally& a = into->joints[j];
    const JointTally& b = from.joints[j];
    a.sum_mm += b.sum_mm;
    a.sum_px += b.sum_px;
    a.sum_dz += b.sum_dz;
    a.sum_du += b.sum_du;
    a.sum_dv += b.sum_dv;
    a.count += b.count;
  }
  into->frames += from.frames;
  into->failed += from.failed;
  into->not_found += from.not_found;
  into->torso_mm.insert(into->torso_mm.end(), from.torso_mm.begin(), from.torso_mm.end());
}

double MeanOf(const Tally& t, std::initializer_list<Joint> joints) {
  double sum = 0;
  long count = 0;
  for (Joint j : joints) {
    sum += t.joints[static_cast<size_t>(j)].sum_mm;
    count += t.joints[static_cast<size_t>(j)].count;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0;
}

double MeanAll(const Tally& t) {
  double sum = 0;
  long count = 0;
  for (const JointTally& jt : t.joints) {
    sum += jt.sum_mm;
    count += jt.count;
  }
  return count > 0 ? sum / static_cast<double>(count) : 0;
}

struct SyntheticArgs {
  uint32_t seed = 1;
  long frames = 30;               // per motion, spread over one loop
  double height_mm = 0;           // 0: the motion's default body
  double girth = 0;               // 0: the default
  double distance_mm = 2500;      // from the camera
  std::set<std::string> motions;  // empty: all
  int width = 320, height = 240;  // the rendered camera's
  bool native = false;            // score at the camera's resolution, not the working one
};

// `truth` with each joint's pixel where `k` projects it (a frame halved to the working
// resolution has its own intrinsics).
Skeleton InImageOf(Skeleton truth, const Intrinsics& k) {
  for (size_t j = 0; j < kJointCount; ++j) {
    JointState& s = truth[static_cast<Joint>(j)];
    if (s.position.z > 0) s.pixel = Project(k, s.position);
  }
  return truth;
}

// Every built-in motion, `frames` frames over one loop, each in its own generated
// room (RandomRoom(seed + k)) with the sensor model; the overall table, then one row
// per motion.
int RunSynthetic(const SyntheticArgs& a, const SkeletonOptions& options) {
  std::vector<std::string> names;
  for (const std::string& n : MotionNames()) {
    if (a.motions.empty() || a.motions.count(n) > 0) names.push_back(n);
  }
  for (const std::string& n : a.motions) {
    if (std::find(MotionNames().begin(), MotionNames().end(), n) == MotionNames().end()) {
      std::fprintf(stderr, "depthcap eval-skeleton: no synthetic motion '%s'\n", n.c_str());
      return 2;
    }
  }
  Tally total;
  std::vector<Tally> per_motion(names.size());
  Progress progress("eval-skeleton", names.size());
  for (size_t k = 0; k < names.size(); ++k) {
    progress.Update(k, names[k]);
    Result<MotionClip> motion = ProceduralMotion(names[k]);
    if (!motion.ok()) {
      std::fprintf(stderr, "depthcap eval-skeleton: %s\n", motion.status().ToString().c_str());
      return 1;
    }
    if (a.height_mm > 0) motion->body.height_mm = a.height_mm;
    if (a.girth > 0) motion->body.girth = a.girth;
    const uint32_t seed = a.seed + static_cast<uint32_t>(k);
    Placement where;
    where.z_mm = a.distance_mm;
    const PerformerRenderer renderer(RandomRoom(seed, where.x_mm, where.z_mm), a.width, a.height);
    DepthFrame working;
    for (long i = 0; i < a.frames; ++i) {
      const double t = motion->duration_s * static_cast<double>(i) / static_cast<double>(a.frames);
      const PerformerFrame f =
          renderer.Render(motion->body, SampleMotion(*motion, t), where, FrameSeed(seed, static_cast<uint64_t>(i)));
      const DepthFrame& scored = a.native ? f.frame : AtWorkingResolution(f.frame, &working);
      ScoreFrame(scored, InImageOf(f.truth, scored.intrinsics), options, &per_motion[k]);
    }
    Merge(per_motion[k], &total);
  }
  progress.Finish();
  const DepthFrame probe(a.width, a.height, Intrinsics::KinectV1(a.width, a.height));
  DepthFrame scratch;
  const DepthFrame& scored = a.native ? probe : AtWorkingResolution(probe, &scratch);
  std::printf("synthetic: %zu motions x %ld frames, %dx%d scored at %dx%d, seed %u, %.0f mm from the camera\n",
              names.size(), a.frames, a.width, a.height, scored.width, scored.height, a.seed, a.distance_mm);
  PrintTable(total);
  std::printf("\n%-13s %6s %9s %7s %9s %10s %9s %9s\n", "motion", "frames", "not_found", "failed", "mean_mm",
              "torso_med", "hands_mm", "feet_mm");
  for (size_t k = 0; k < names.size(); ++k) {
    const Tally& t = per_motion[k];
    std::printf("%-13s %6ld %9ld %7ld %9.1f %10.1f %9.1f %9.1f\n", names[k].c_str(), t.frames, t.not_found, t.failed,
                MeanAll(t), Median(t.torso_mm), MeanOf(t, {Joint::kLeftHand, Joint::kRightHand}),
                MeanOf(t, {Joint::kLeftFoot, Joint::kRightFoot}));
  }
  return total.frames - total.failed > 0 ? 0 : 1;
}

// The learned estimator against the morphological skeleton, per subject.
struct ForestTally {
  PoseTally forest;       // every frame with a person and a full truth
  PoseTally morph;        // of those, where the morphological skeleton succeeded
  PoseTally forest_same;  // the estimator on the morphological skeleton's frames
  long morph_failed = 0;
  long no_person = 0;
  long votes = 0, pixels = 0;
};

void ScoreForestFrame(const forest::Forest& model, const forest::EstimatorOptions& estimator, const DepthFrame& frame,
                      const Skeleton& truth, const SkeletonOptions* options, ForestTally* t) {
  if (!HasEveryJoint(truth)) return;
  const Result<Segmentation> person = SegmentPerson(frame);
  if (!person.ok()) {
    ++t->no_person;
    return;
  }
  forest::EstimateStats stats;
  const Result<Skeleton> ours = forest::EstimateSkeleton(model, frame, person->mask, estimator, &stats);
  if (!ours.ok()) {
    ++t->no_person;
    return;
  }
  t->votes += stats.votes, t->pixels += stats.pixels;
  t->forest.Add(*ours, truth);
  if (options == nullptr) return;
  const Result<Skeleton> morph = MorphologicalSkeleton(frame, person->mask, *options);
  if (!morph.ok()) {
    ++t->morph_failed;
    return;
  }
  t->morph.Add(*morph, truth);
  t->forest_same.Add(*ours, truth);
}

double GroupMean(const PoseTally& t, std::initializer_list<Joint> joints) {
  double sum = 0;
  long count = 0;
  for (Joint j : joints) sum += t.joint_sum[static_cast<size_t>(j)], count += t.joint_count[static_cast<size_t>(j)];
  return count > 0 ? sum / static_cast<double>(count) : 0;
}

void PrintForestRow(const char* name, const PoseTally& t) {
  std::printf("%-26s %6ld %8.1f %6.1f %8.1f %8.1f %8.1f\n", name, t.frames, t.mpjpe_root(), t.p(),
              GroupMean(t, {Joint::kLeftHand, Joint::kRightHand}), GroupMean(t, {Joint::kLeftFoot, Joint::kRightFoot}),
              t.mpjpe_abs());
}

void PrintForestReport(const std::map<int, ForestTally>& subjects) {
  ForestTally all;
  for (const auto& [subject, t] : subjects) {
    all.forest.Merge(t.forest), all.morph.Merge(t.morph), all.forest_same.Merge(t.forest_same);
    all.morph_failed += t.morph_failed, all.no_person += t.no_person, all.votes += t.votes, all.pixels += t.pixels;
  }
  std::printf("root-relative joint error, mm (root = torso; p = frames with mean <= 150 mm)\n\n");
  std::printf("%-11s %9s %9s\n", "joint", "forest", "morph");
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == static_cast<size_t>(Joint::kTorso)) continue;
    const auto mean = [j](const PoseTally& t) {
      return t.joint_count[j] > 0 ? t.joint_sum[j] / static_cast<double>(t.joint_count[j]) : 0.0;
    };
    std::printf("%-11s %9.1f %9.1f\n", std::string(JointName(static_cast<Joint>(j))).c_str(), mean(all.forest),
                mean(all.morph));
  }
  std::printf("\n%-26s %6s %8s %6s %8s %8s %8s\n", "estimator", "frames", "root_mm", "p_%", "hands_mm", "feet_mm",
              "abs_mm");
  for (const auto& [subject, t] : subjects) {
    std::printf("s%02d\n", subject);
    PrintForestRow("  forest", t.forest);
    PrintForestRow("  forest, morph's frames", t.forest_same);
    PrintForestRow("  morphological", t.morph);
  }
  std::printf("all\n");
  PrintForestRow("  forest", all.forest);
  PrintForestRow("  forest, morph's frames", all.forest_same);
  PrintForestRow("  morphological", all.morph);
  std::printf(
      "no person on %ld frames; morphological skeleton failed on %ld; forest: %.0f pixels and %.0f votes "
      "per frame\n",
      all.no_person, all.morph_failed,
      all.forest.frames > 0 ? static_cast<double>(all.pixels) / static_cast<double>(all.forest.frames) : 0.0,
      all.forest.frames > 0 ? static_cast<double>(all.votes) / static_cast<double>(all.forest.frames) : 0.0);
}

int RunForestEval(const std::string& model_path, const forest::EstimatorOptions& estimator,
                  const std::vector<MsrSequence>& chosen, long step, const SkeletonOptions* options) {
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(model_path);
  Result<forest::Forest> model = bytes.ok() ? forest::ParseForest(*bytes) : Result<forest::Forest>(bytes.status());
  if (!model.ok()) {
    std::fprintf(stderr, "depthcap eval-skeleton: %s\n", model.status().WithContext(model_path).ToString().c_str());
    return 1;
  }
  std::map<int, ForestTally> subjects;  // by subject, in order
  Progress progress("eval-skeleton", chosen.size());
  for (size_t i = 0; i < chosen.size(); ++i) {
    progress.Update(i, chosen[i].name());
    ForestTally* tally = &subjects[chosen[i].subject];
    ForEachMsrFrame("eval-skeleton", chosen[i], static_cast<size_t>(step),
                    [&](const DepthFrame& frame, const Skeleton& truth) {
                      ScoreForestFrame(*model, estimator, frame, truth, options, tally);
                    });
  }
  progress.Finish();
  PrintForestReport(subjects);
  long scored = 0;
  for (const auto& s : subjects) scored += s.second.forest.frames;
  return scored > 0 ? 0 : 1;
}

// Parses "JOINT=MM,..." into `out` (by Joint): JOINT an OSCeleton name or a pair
// ("hands", "elbows", "feet", "knees", "shoulders", "hips": both sides); false on a
// bad entry or a value outside min..max.
bool ParseJointValues(const std::string& text, int32_t min, int32_t max, std::array<int32_t, kJointCount>* out) {
  static const std::map<std::string, std::pair<Joint, Joint>> kPairs = {
      {"hands", {Joint::kLeftHand, Joint::kRightHand}},
      {"elbows", {Joint::kLeftElbow, Joint::kRightElbow}},
      {"feet", {Joint::kLeftFoot, Joint::kRightFoot}},
      {"knees", {Joint::kLeftKnee, Joint::kRightKnee}},
      {"shoulders", {Joint::kLeftShoulder, Joint::kRightShoulder}},
      {"hips", {Joint::kLeftHip, Joint::kRightHip}}};
  if (text.empty()) return true;  // no list: the defaults stay
  for (const std::string& item : SplitCommaList(text)) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos) return false;
    const std::string name = item.substr(0, eq);
    char* end = nullptr;
    const long v = std::strtol(item.c_str() + eq + 1, &end, 10);
    if (end == item.c_str() + eq + 1 || *end != '\0' || v < min || v > max) return false;
    Joint j;
    if (const auto pair = kPairs.find(name); pair != kPairs.end()) {
      (*out)[static_cast<size_t>(pair->second.first)] = static_cast<int32_t>(v);
      (*out)[static_cast<size_t>(pair->second.second)] = static_cast<int32_t>(v);
    } else if (JointFromName(name, &j)) {
      (*out)[static_cast<size_t>(j)] = static_cast<int32_t>(v);
    } else {
      return false;
    }
  }
  return true;
}

int RunEvalSkeleton(const std::vector<std::string>& args) {
  ArgParser p("eval-skeleton", args);
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap eval-skeleton --data DIR [--subjects 1,2,...] [--limit N] [--depth-offset MM]\n"
        "       depthcap eval-skeleton --data DIR --model MODEL [--subjects 2,4,6,8] [--frame-step N] [--limit N]\n"
        "       depthcap eval-skeleton --synthetic [--seed S] [--frames N] [--motions a,b] [--height-mm H]\n"
        "                              [--girth G] [--distance-mm D] [--depth-offset MM] [--res WxH]\n"
        "                              [--native-resolution]\n"
        "  --data DIR       MSR Action3D folder: against its skeleton3D.txt\n"
        "  --model MODEL    the learned estimator (depthcap train-pose) beside the morphological skeleton,\n"
        "                   root-relative per joint and subject (default subjects 2,4,6,8)\n"
        "  --frame-step N   with --model: every N-th frame (default 1)\n"
        "  --forest-only    with --model: skip the morphological skeleton (quicker)\n"
        "  --vote-pixels N  with --model: about N person pixels vote (default 250)\n"
        "  --vote-radius MM with --model: longer votes are dropped (default 200)\n"
        "  --seed-cell-bits B   with --model: mean shift starts in the densest cell of edge 2^B mm (default 9;\n"
        "                   0: at the mean of the votes)\n"
        "  --joint-vote-radius J=MM,..  with --model: per-joint vote radii, 0: --vote-radius (J: l_hand, ...,\n"
        "                   or hands, feet, elbows, knees, shoulders, hips: both sides; default\n"
        "                   torso=250,elbows=150,hands=150,knees=250,feet=300)\n"
        "  --candidates N   with --model: mean-shift modes per bounded joint, from the N heaviest seed cells\n"
        "                   (1..8, default 3)\n"
        "  --max-bone J=MM,..  with --model: a joint's longest distance from its parent joint, 0: none\n"
        "                   (default elbows=320,hands=420,knees=640,feet=540)\n"
        "  --windows R,R,.. with --model: the mean shift's window radii, mm (default 400,200,100)\n"
        "  --gather-cell-bits B with --model: votes gathered into cells of edge 2^B mm first (default 5; 0: off)\n"
        "  --front-points N with --model: the person's N points nearest the camera favour the hands' candidates\n"
        "                   near them (default 2; 0: off); --front-ahead MM: each that much nearer than the\n"
        "                   torso (default 150), --front-separation MM: apart (default 200), --front-radius MM:\n"
        "                   a candidate that near (default 150) has its support times --front-factor F (default 4)\n"
        "  --synthetic      the built-in motions rendered into generated rooms, against exact joints\n"
        "  --seed S         rooms and sensor noise (default 1; motion k uses S + k)\n"
        "  --frames N       frames per motion, over one loop (default 30)\n"
        "  --motions a,b    a subset of: high_wave both_arms_up squat front_kick punch side_step bow jump idle\n"
        "  --height-mm H    the performer's height (500..2500; default 1750)\n"
        "  --girth G        limb and trunk thickness (0.5..2; default 1)\n"
        "  --distance-mm D  from the camera (800..5000; default 2500)\n"
        "  --res WxH        the rendered camera: 320x240 (default) or 640x480\n"
        "  --native-resolution  score frames at the camera's resolution, not halved to the pipeline's\n"
        "                   working resolution (320 wide) as the daemon does\n");
    return 0;
  }
  const bool synthetic = p.Flag("--synthetic");
  const std::string data = p.Option("--data", "");
  const std::string subjects_text = p.Option("--subjects", "");
  const long limit = p.IntOption("--limit", 0);
  const std::string model = p.Option("--model", "");
  const long frame_step = p.IntOption("--frame-step", 1);
  const bool forest_only = p.Flag("--forest-only");
  if (forest_only && model.empty()) p.Error("--forest-only needs --model");
  forest::EstimatorOptions estimator;
  estimator.target_pixels = static_cast<int>(p.IntOption("--vote-pixels", estimator.target_pixels));
  estimator.vote_radius_mm = static_cast<int>(p.IntOption("--vote-radius", estimator.vote_radius_mm));
  estimator.seed_cell_bits = static_cast<int>(p.IntOption("--seed-cell-bits", estimator.seed_cell_bits));
  estimator.gather_cell_bits = static_cast<int>(p.IntOption("--gather-cell-bits", estimator.gather_cell_bits));
  const std::string windows_text = p.Option("--windows", "");
  if (!windows_text.empty()) {
    size_t n = 0;
    estimator.windows_mm.fill(0);
    for (const std::string& w : SplitCommaList(windows_text)) {
      const long r = std::atol(w.c_str());
      if (r < 1 || r > 5000 || n == estimator.windows_mm.size()) {
        p.Error("--windows: up to 8 radii of 1..5000 mm, like 300,150,100");
        break;
      }
      estimator.windows_mm[n++] = static_cast<int32_t>(r);
    }
  }
  if (!ParseJointValues(p.Option("--joint-vote-radius", ""), 0, 30000, &estimator.joint_vote_radius_mm))
    p.Error("--joint-vote-radius: expected JOINT=MM,... (an OSCeleton name or hands, elbows, feet, knees, ...)");
  if (!ParseJointValues(p.Option("--max-bone", ""), 0, 5000, &estimator.max_bone_mm))
    p.Error("--max-bone: expected JOINT=MM,... (an OSCeleton name or hands, elbows, feet, knees, ...)");
  estimator.candidates = static_cast<int>(p.IntOption("--candidates", estimator.candidates));
  forest::FrontCue& front = estimator.front;
  front.points = static_cast<int>(p.IntOption("--front-points", front.points));
  front.min_ahead_mm = static_cast<int32_t>(p.IntOption("--front-ahead", front.min_ahead_mm));
  front.separation_mm = static_cast<int32_t>(p.IntOption("--front-separation", front.separation_mm));
  front.radius_mm = static_cast<int32_t>(p.IntOption("--front-radius", front.radius_mm));
  front.support_factor = static_cast<int32_t>(p.IntOption("--front-factor", front.support_factor));
  if (front.points < 0 || front.points > 64) p.Error("--front-points must be 0..64");
  if (front.min_ahead_mm < 0 || front.min_ahead_mm > 5000) p.Error("--front-ahead must be 0..5000");
  if (front.separation_mm < 0 || front.separation_mm > 5000) p.Error("--front-separation must be 0..5000");
  if (front.radius_mm < 1 || front.radius_mm > 5000) p.Error("--front-radius must be 1..5000");
  if (front.support_factor < 1 || front.support_factor > 1000) p.Error("--front-factor must be 1..1000");
  if (estimator.candidates < 1 || estimator.candidates > forest::kMaxCandidates) p.Error("--candidates must be 1..8");
  if (estimator.gather_cell_bits < 0 || estimator.gather_cell_bits > 10) p.Error("--gather-cell-bits must be 0..10");
  if (estimator.target_pixels < 1 || estimator.target_pixels > 100000) p.Error("--vote-pixels must be 1..100000");
  if (estimator.vote_radius_mm < 1 || estimator.vote_radius_mm > 30000) p.Error("--vote-radius must be 1..30000");
  if (estimator.seed_cell_bits < 0 || estimator.seed_cell_bits > 12) p.Error("--seed-cell-bits must be 0..12");
  SkeletonOptions options;
  options.joint_depth_offset_mm = static_cast<float>(p.DoubleOption("--depth-offset", options.joint_depth_offset_mm));
  std::set<int> subjects;
  if (!ParseNumberList(subjects_text, 1, 99, &subjects)) p.Error("--subjects: expected numbers like 1,2,3");
  if (synthetic) {
    SyntheticArgs a;
    a.seed = static_cast<uint32_t>(p.IntOption("--seed", 1, 0, UINT32_MAX));
    a.frames = p.IntOption("--frames", 30);
    a.height_mm = p.DoubleOption("--height-mm", 0);
    a.girth = p.DoubleOption("--girth", 0);
    a.distance_mm = p.DoubleOption("--distance-mm", 2500);
    const std::string res = p.Option("--res", "320x240");
    if (res == "640x480") {
      a.width = 640, a.height = 480;
    } else if (res != "320x240") {
      p.Error("--res must be 320x240 or 640x480");
    }
    a.native = p.Flag("--native-resolution");
    const std::string motions = p.Option("--motions", "");
    if (!motions.empty()) {
      for (const std::string& name : SplitCommaList(motions)) {
        if (name.empty()) p.Error("--motions: an empty name");
        a.motions.insert(name);
      }
    }
    if (!data.empty() || !subjects.empty() || limit != 0 || !model.empty())
      p.Error("--synthetic takes no --data, --subjects, --limit or --model");
    if (a.frames < 1) p.Error("--frames must be at least 1");
    if (a.height_mm != 0 && !(a.height_mm >= 500 && a.height_mm <= 2500)) p.Error("--height-mm must be 500..2500");
    if (a.girth != 0 && !(a.girth >= 0.5 && a.girth <= 2)) p.Error("--girth must be 0.5..2");
    if (!(a.distance_mm >= 800 && a.distance_mm <= 5000)) p.Error("--distance-mm must be 800..5000");
    if (!p.Finish(0, 0)) return 2;
    return RunSynthetic(a, options);
  }
  if (data.empty()) p.Error("--data DIR (or --synthetic) is required");
  if (frame_step < 1 || frame_step > 1000) p.Error("--frame-step must be 1..1000");
  if (model.empty() && frame_step != 1) p.Error("--frame-step needs --model");
  if (!model.empty() && subjects.empty()) subjects = {2, 4, 6, 8};
  if (!p.Finish(0, 0)) return 2;
  Result<std::vector<MsrSequence>> listed = ListMsrSequences(data, subjects);
  if (!listed.ok()) {
    std::fprintf(stderr, "depthcap eval-skeleton: %s\n", listed.status().ToString().c_str());
    return 1;
  }
  std::vector<MsrSequence> chosen = std::move(*listed);
  if (limit > 0 && chosen.size() > static_cast<size_t>(limit)) chosen.resize(static_cast<size_t>(limit));
  if (!model.empty()) return RunForestEval(model, estimator, chosen, frame_step, forest_only ? nullptr : &options);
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

const CommandRegistration kEvalSkeleton{"eval-skeleton",
                                        "(--data DIR [--subjects 1,2,...] [--limit N] [--model MODEL [--frame-step N]] "
                                        "| --synthetic [--seed S] [--frames N])"
                                        " [--depth-offset MM]",
                                        "morphological skeleton (and a learned model) vs ground truth (MSR Action3D, "
                                        "or synthetic with exact joints): per-joint error in mm",
                                        RunEvalSkeleton, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
