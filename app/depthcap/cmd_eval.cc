// depthcap eval: the whole matching pipeline on MSR Action3D, cross-subject. The
// database is built in memory from the train subjects (segment + descriptor +
// ground-truth skeletons + the live morphological skeleton, as enrollment does);
// every test sequence is matched: action recognition (the whole sequence: the FLANN
// shortlist, then DTW 1-NN or k-NN vote, or the streaming matcher's votes) and the
// per-frame pose of the streaming matcher (lib/pose/refine.h: top motions, nearest
// frames, fusion with the live skeleton, smoothing), against the ground truth. Every
// choice (pose recipe, fusion weights, action rule) is made on the train subjects
// alone, leaving one out (eval_pose.h, eval_match.h). Writes OUTDIR/report.md and PNG
// plots; docs/accuracy.md explains the tables.
//
// Joint errors: absolute MPJPE over the 15 joints; root-relative (root = torso, the
// dataset's spine joint) over the 14 others; PCK@100 mm and the paper's p (a frame is
// right when its root-relative mean joint error is <= 150 mm) root-relative too.
// Frames without a segmented person are not scored (their share is reported).
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <future>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/eval_cache.h"
#include "app/depthcap/eval_features.h"
#include "app/depthcap/eval_match.h"
#include "app/depthcap/eval_pose.h"
#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/projection.h"
#include "lib/enroll/enroll.h"
#include "lib/image/png.h"
#include "lib/image/rgb_image.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
#include "lib/match/features.h"
#include "lib/match/frame_index.h"
#include "lib/match/matcher.h"
#include "lib/match/shortlist.h"
#include "lib/pose/retarget.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "platform/fs/atomic_file.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

constexpr double kFy = 285.0;  // Intrinsics::KinectV1(320, 240).fy

std::string Fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

Status LoadSequence(const MsrSequence& seq, EvalSequence* out) {
  out->seq = seq;
  Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
  if (!depth.ok()) return depth.status();
  Result<std::vector<MsrSkeleton>> truth = ReadMsrSkeletons(seq.skeleton_path);
  if (!truth.ok()) return truth.status();
  const size_t n = std::min(depth->frames.size(), truth->size());
  out->frames_read = n;
  const DescriptorParams paper{128, 16, false}, both{128, 16, true};
  for (size_t i = 0; i < n; ++i) {
    const DepthFrame& frame = depth->frames[i];
    const Result<Segmentation> person = SegmentPerson(frame);
    if (!person.ok()) continue;
    const Result<Descriptor> a = DescribeMask(person->mask, paper), b = DescribeMask(person->mask, both);
    if (!a.ok() || !b.ok()) continue;
    EvalFrame f;
    f.fd_paper = a->values;
    f.fd_both = b->values;
    const Result<Descriptor> proj = DescribeProjections(frame, person->mask, ProjectionParams{}, kProjectionDescriptor);
    if (proj.ok()) f.fd_proj = proj->values;
    f.stats = ToStoredStats(person->stats);
    f.truth = MsrToSkeleton((*truth)[i], frame.intrinsics);
    const Result<Skeleton> morph = MorphologicalSkeleton(frame, person->mask);
    f.has_morph = morph.ok();
    if (morph.ok()) f.morph = *morph;
    f.view = ViewPerson(frame, person->mask, kEvalViewStep);
    out->frames.push_back(std::move(f));
  }
  return Status::Ok();
}

// Reads and describes every sequence, two at a time, with progress on a terminal.
std::vector<EvalSequence> LoadAll(const std::vector<MsrSequence>& seqs) {
  std::vector<EvalSequence> out(seqs.size());
  std::atomic<size_t> next{0};
  Progress progress("eval: reading", seqs.size());
  auto worker = [&]() {
    for (size_t i = next++; i < seqs.size(); i = next++) {
      const Status s = LoadSequence(seqs[i], &out[i]);
      if (!s.ok()) std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
    }
  };
  std::future<void> other = std::async(std::launch::async, worker);
  while (other.wait_for(std::chrono::milliseconds(200)) != std::future_status::ready) {
    progress.Update(std::min(next.load(), seqs.size()), "");
  }
  progress.Finish();
  other.get();
  (void)worker;
  return out;
}

// The per-frame data from `cache` when it holds these sequences; otherwise read and
// computed, and written to `cache` (when named) for the next run.
std::vector<EvalSequence> LoadOrCache(const std::vector<MsrSequence>& seqs, const std::string& cache) {
  if (!cache.empty()) {
    Result<std::vector<EvalSequence>> cached = LoadEvalCache(cache, seqs);
    if (cached.ok()) return std::move(*cached);
    std::fprintf(stderr, "depthcap eval: %s; computing\n", cached.status().ToString().c_str());
  }
  std::vector<EvalSequence> loaded = LoadAll(seqs);
  if (!cache.empty()) {
    const Status s = SaveEvalCache(cache, loaded);
    if (!s.ok()) std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
  }
  return loaded;
}

struct EvalConfig {
  FeatureSpec spec;
  bool db_live_skeleton = false;
  MatcherParams mp;
  ShortlistParams action_sp;  // whole-sequence recognition; max_motions 0: bound-ordered exact search
  size_t keep = 16;  // top motions kept per streamed frame
  size_t keep_near = 32;  // nearest frames kept per streamed frame
  bool steady_height = false;
  bool separate_pose = false;  // nearest frames for the pose by pose_spec's features
  FeatureSpec pose_spec;
  SilhouetteParams silhouette;  // the pose's silhouette weights (--silhouette-*)
  const FeatureSpec* pose() const { return separate_pose ? &pose_spec : nullptr; }
};

// One feature set of the ablation: actions by whole-sequence DTW and streaming
// votes, and the streamed frames of every query (for the pose variants).
struct FeatureRun {
  std::string name;
  ActionResult actions;
  std::vector<StreamedSequence> streams;
};

FeatureRun RunFeatures(const FeatureSpec& spec, const EvalConfig& cfg, const std::vector<const EvalSequence*>& train,
                       const std::vector<const EvalSequence*>& test, bool full) {
  FeatureRun run;
  run.name = FeatureSetName(spec.set);
  if (spec.projection_weight > 0) run.name = "+ side/top projection descriptors (weight " + Fmt("%g", spec.projection_weight) + ")";
  MatchSetup setup;
  BuildSetup(train, spec, cfg.db_live_skeleton, &setup, spec.set == cfg.spec.set ? cfg.pose() : nullptr);
  setup.steady_height = cfg.steady_height;
  Progress progress(std::string("eval: ") + run.name, test.size());
  for (size_t t = 0; t < test.size(); ++t) {
    progress.Update(t, test[t]->seq.name());
    run.streams.push_back(StreamSequence(*test[t], setup, true, cfg.mp, cfg.keep, cfg.keep_near));
  }
  progress.Finish();
  run.actions = RecogniseActions(setup, test, cfg.action_sp, &run.streams, full);
  return run;
}

// Leave one train subject out: each train subject's sequences streamed against the
// other train subjects' database (for choosing pose variants and learning fusion
// weights on train data only).
// The neighbours per frame tried for whole-sequence recognition (chosen on train LOSO).
constexpr size_t kActionNeighbours[] = {8, 32, 64};

void AddActions(const ActionResult& a, ActionResult* total) {
  total->queries += a.queries, total->right_short += a.right_short, total->right_votes += a.right_votes;
  for (size_t i = 0; i < a.right_knn.size(); ++i) total->right_knn[i] += a.right_knn[i];
}

std::vector<StreamedSequence> LeaveOneSubjectOut(const std::vector<const EvalSequence*>& train, const EvalConfig& cfg,
                                                 std::vector<ActionResult>* actions) {
  std::set<int> subjects;
  for (const EvalSequence* s : train) subjects.insert(s->seq.subject);
  std::vector<StreamedSequence> out;
  actions->assign(std::size(kActionNeighbours), ActionResult{});
  for (int held : subjects) {
    std::vector<const EvalSequence*> db, queries;
    for (const EvalSequence* s : train) (s->seq.subject == held ? queries : db).push_back(s);
    MatchSetup setup;
    BuildSetup(db, cfg.spec, cfg.db_live_skeleton, &setup, cfg.pose());
    setup.steady_height = cfg.steady_height;
    std::vector<StreamedSequence> streams;
    for (const EvalSequence* q : queries) streams.push_back(StreamSequence(*q, setup, true, cfg.mp, cfg.keep, cfg.keep_near));
    for (size_t n = 0; n < std::size(kActionNeighbours); ++n) {
      ShortlistParams sp = cfg.action_sp;
      sp.neighbours = kActionNeighbours[n];
      AddActions(RecogniseActions(setup, queries, sp, &streams, false), &(*actions)[n]);
    }
    out.insert(out.end(), streams.begin(), streams.end());
  }
  return out;
}

// The retrieval floor: per query frame (every `step`-th), the root-relative mean joint
// error of the database frame whose output skeleton, scaled as Retarget scales it,
// is nearest the truth; the mean over those frames and their share within 150 mm.
struct Floor {
  double mean_mm = 0, p = 0;
};
Floor RetrievalFloor(const MatchSetup& setup, const std::vector<const EvalSequence*>& queries, size_t step) {
  constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);
  auto relative = [](const Skeleton& s, std::vector<Point3>* out) {
    for (size_t j = 0; j < kJointCount; ++j) {
      if (j == kRoot) continue;
      const Point3 a = s.joints[j].position, r = s.joints[kRoot].position;
      out->push_back({a.x - r.x, a.y - r.y, a.z - r.z});
    }
  };
  std::vector<Point3> db;  // per database frame, its 14 root-relative joints
  std::vector<float> db_height;
  for (const EvalFrame* f : setup.db_frames) {
    relative(f->truth, &db);
    db_height.push_back(AnchorOf(f->stats, setup.spec.fy).height_mm);
  }
  const size_t n = kJointCount - 1;
  double sum = 0;
  long frames = 0, right = 0;
  for (const EvalSequence* q : queries) {
    for (size_t i = 0; i < q->frames.size(); i += step) {
      const EvalFrame& f = q->frames[i];
      if (!HasEveryJoint(f.truth)) continue;  // the tracker lost the person: no truth
      std::vector<Point3> truth;
      relative(f.truth, &truth);
      const float live_h = AnchorOf(f.stats, setup.spec.fy).height_mm;
      double best = 1e30;
      for (size_t d = 0; d < db_height.size(); ++d) {
        const float s = db_height[d] > 0 && live_h > 0 ? std::clamp(live_h / db_height[d], 0.8f, 1.25f) : 1.0f;
        double e = 0;
        for (size_t j = 0; j < n && e < best * static_cast<double>(n); ++j) {
          const Point3& a = db[d * n + j];
          const double dx = s * a.x - truth[j].x, dy = s * a.y - truth[j].y, dz = s * a.z - truth[j].z;
          e += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        best = std::min(best, e / static_cast<double>(n));
      }
      sum += best;
      right += best <= 150.0;
      ++frames;
    }
  }
  return frames ? Floor{sum / static_cast<double>(frames), 100.0 * static_cast<double>(right) / static_cast<double>(frames)} : Floor{};
}

// The truth with its knees and feet swapped left for right (MSR Action3D's tracker
// crosses them: in s02 the left knee and foot lie right of the right ones while the
// hips and shoulders do not in 56% of frames, in the other subjects 0-3%).
Skeleton LegsSwapped(const Skeleton& s) {
  Skeleton out = s;
  std::swap(out[Joint::kLeftKnee], out[Joint::kRightKnee]);
  std::swap(out[Joint::kLeftFoot], out[Joint::kRightFoot]);
  return out;
}

// `streams` scored with each frame's truth read either way round for the knees and
// feet (whichever is nearer the output), given `as_is`, their ScoreVariant with the
// truth as it is: a diagnostic of that defect, never a headline.
PoseTally ScoreLegsEitherWay(const std::vector<StreamedSequence>& streams, const PoseVariant& v, const JointFusion& fusion,
                             const PoseTally& as_is) {
  std::vector<StreamedSequence> a = streams;
  std::vector<EvalFrame> swapped_frames;
  size_t n = 0;
  for (const StreamedSequence& s : streams) n += s.frames.size();
  swapped_frames.reserve(n);
  for (StreamedSequence& s : a) {
    for (StreamedFrame& f : s.frames) {
      swapped_frames.push_back(*f.frame);
      swapped_frames.back().truth = LegsSwapped(f.frame->truth);
    }
  }
  size_t k = 0;
  for (StreamedSequence& s : a) {
    for (StreamedFrame& f : s.frames) f.frame = &swapped_frames[k++];
  }
  const PoseTally other = ScoreVariant(a, v, fusion);
  PoseTally best;  // per frame the smaller error; only the frame-level figures
  for (size_t i = 0; i < as_is.frame_errors.size(); ++i) {
    const float e = std::min(as_is.frame_errors[i], other.frame_errors[i]);
    best.frame_errors.push_back(e);
    best.root_sum += e;
    best.right += e <= 150.0f;
    ++best.frames;
  }
  return best;
}

// Plots ---------------------------------------------------------------------------

Rgb Heat(double x) {
  const double c = std::clamp(x, 0.0, 1.0);
  return {static_cast<uint8_t>(255 * (1 - c)), static_cast<uint8_t>(255 * (1 - c)), 255};
}

RgbImage ConfusionImage(const std::vector<std::vector<int>>& m) {
  const int cell = 16;
  RgbImage img(21 * cell, 21 * cell, {255, 255, 255});
  for (size_t t = 1; t <= 20; ++t) {
    int row = 0;
    for (int v : m[t]) row += v;
    for (size_t p = 0; p <= 20; ++p) {
      const double share = row > 0 ? static_cast<double>(m[t][p]) / row : 0;
      for (int y = 0; y < cell - 1; ++y)
        for (int x = 0; x < cell - 1; ++x) img.Set(static_cast<int>(p) * cell + x, static_cast<int>(t) * cell + y, Heat(share));
    }
  }
  return Enlarge(img, 2);
}

RgbImage CdfImage(const std::vector<const PoseTally*>& tallies) {
  const int w = 500, h = 300;
  RgbImage img(w, h, {255, 255, 255});
  const Rgb colours[] = {{200, 0, 0}, {0, 120, 0}, {0, 0, 200}, {200, 120, 0}, {120, 0, 160}};
  for (int x = 0; x <= 400; x += 50) DrawLine(&img, static_cast<float>(x + 50), 0, static_cast<float>(x + 50), h - 20, {220, 220, 220});
  DrawLine(&img, 50 + 150, 0, 50 + 150, h - 20, {120, 120, 120});  // 150 mm
  for (size_t k = 0; k < tallies.size(); ++k) {
    std::vector<float> e = tallies[k]->frame_errors;
    std::sort(e.begin(), e.end());
    for (size_t i = 1; i < e.size(); ++i) {
      const float y0 = static_cast<float>(h - 20) * (1.0f - static_cast<float>(i - 1) / static_cast<float>(e.size()));
      const float y1 = static_cast<float>(h - 20) * (1.0f - static_cast<float>(i) / static_cast<float>(e.size()));
      DrawLine(&img, 50 + std::min(e[i - 1], 450.0f), y0, 50 + std::min(e[i], 450.0f), y1, colours[k % 5]);
    }
  }
  return img;
}

RgbImage JointImage(const std::vector<const PoseTally*>& tallies) {
  const int bar = 8, group = bar * static_cast<int>(tallies.size()) + 6, h = 300;
  RgbImage img(group * static_cast<int>(kJointCount) + 10, h, {255, 255, 255});
  const Rgb colours[] = {{200, 0, 0}, {0, 120, 0}, {0, 0, 200}, {200, 120, 0}, {120, 0, 160}};
  for (int mm = 0; mm <= 300; mm += 50) DrawLine(&img, 0, static_cast<float>(h - mm * h / 320), static_cast<float>(img.width), static_cast<float>(h - mm * h / 320), {225, 225, 225});
  for (size_t j = 0; j < kJointCount; ++j) {
    for (size_t k = 0; k < tallies.size(); ++k) {
      const long n = tallies[k]->joint_count[j];
      const double e = n ? tallies[k]->joint_sum[j] / static_cast<double>(n) : 0;
      const int top = h - static_cast<int>(std::min(e, 320.0) * h / 320);
      const int x0 = 5 + static_cast<int>(j) * group + static_cast<int>(k) * bar;
      for (int y = top; y < h; ++y)
        for (int x = x0; x < x0 + bar - 1; ++x) img.Set(x, y, colours[k % 5]);
    }
  }
  return img;
}

bool WritePng(const std::string& path, const RgbImage& img) {
  const Status s = WriteFileAtomically(path, EncodePng(img));
  if (!s.ok()) std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
  return s.ok();
}

// Report ----------------------------------------------------------------------------

void PoseRow(std::string* md, const std::string& name, const std::string& acc, const PoseTally& t) {
  char line[512];
  std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f | %.1f | %.1f |\n", name.c_str(), acc.c_str(),
                t.mpjpe_abs(), t.mpjpe_root(), t.pck100(), t.p());
  *md += line;
}

struct VariantRow {
  PoseVariant v;
  PoseTally train, test;
};

// True when `candidate` (train LOSO) is better in p and no worse in mean error than
// `incumbent`: the rule for the steps added for p (a higher p bought with a higher
// mean error, or a gain within a few frames, is not taken).
bool BetterForP(const PoseTally& candidate, const PoseTally& incumbent) {
  return candidate.p() > incumbent.p() && candidate.mpjpe_root() <= incumbent.mpjpe_root();
}

// The robust per-joint average (RefinePose's keep_share) of the mean `plain` (its
// pool of top motions and nearest frames) and of wider pools (16 nearest frames and
// the top-8 motions; 32 and 8), keeping 3/4, 1/2 or 1/4 of the candidates per joint.
// Added to `rows` through `add`; returns the best by BetterForP (`plain` unless one
// beats it): p is the measure these steps aim at (the tail of bad frames).
template <typename Add>
PoseVariant RobustAverageRows(const PoseVariant& plain, std::vector<VariantRow>* rows, Add add) {
  PoseVariant best = plain;
  PoseTally best_tally;
  for (const VariantRow& r : *rows) {
    if (r.v.top_k == plain.top_k && r.v.near_k == plain.near_k && r.v.keep == 1.0f) best_tally = r.train;
  }
  std::vector<std::pair<size_t, size_t>> pools{{plain.near_k, plain.top_k}};
  for (std::pair<size_t, size_t> p : {std::pair<size_t, size_t>{16, 8}, {32, 8}}) {
    if (p != pools[0]) pools.push_back(p);
  }
  for (const auto& [near, top] : pools) {
    for (float keep : {0.75f, 0.5f, 0.25f}) {
      char name[160];
      std::snprintf(name, sizeof name, "robust mean of the %zu nearest frames and the top-%zu motions' frames, "
                    "per joint the %.0f%% nearest the median", near, top, static_cast<double>(100 * keep));
      PoseVariant v = plain;
      v.name = name, v.near_k = near, v.top_k = top, v.keep = keep;
      add(v);
      if (BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
    }
  }
  return best;
}

// Unsure frames averaged wider (PoseRecipe::widen_above_mm; wide pool: the top-8
// motions and 32 nearest frames): thresholds at the 50th, 70th, 85th and 95th
// percentile of the pool's PoseSpread over the train LOSO frames. Returns the best by
// BetterForP (`plain` unless one beats it), like RobustAverageRows.
template <typename Add>
PoseVariant WidenRows(const PoseVariant& plain, const std::vector<StreamedSequence>& loso,
                      std::vector<VariantRow>* rows, Add add) {
  std::vector<float> spread;
  for (const StreamedSequence& s : loso) {
    for (const StreamedFrame& f : s.frames) {
      std::vector<Skeleton> pool(f.top.begin(), f.top.begin() + static_cast<long>(std::min(plain.top_k, f.top.size())));
      pool.insert(pool.end(), f.near.begin(), f.near.begin() + static_cast<long>(std::min(plain.near_k, f.near.size())));
      spread.push_back(PoseSpread(pool));
    }
  }
  PoseVariant best = plain;
  if (spread.empty()) return best;
  std::sort(spread.begin(), spread.end());
  PoseTally best_tally = rows->back().train;
  for (const VariantRow& r : *rows) {
    if (r.v.top_k == plain.top_k && r.v.near_k == plain.near_k && r.v.keep == plain.keep && r.v.widen == 0) {
      best_tally = r.train;
    }
  }
  for (double q : {0.5, 0.7, 0.85, 0.95}) {
    PoseVariant v = plain;
    v.widen = std::round(spread[static_cast<size_t>(q * static_cast<double>(spread.size() - 1))]);
    char name[192];
    std::snprintf(name, sizeof name, "the same, but frames whose candidates spread more than %.0f mm (train "
                  "percentile %.0f) average the top-8 motions and 32 nearest frames", static_cast<double>(v.widen), 100 * q);
    v.name = name;
    add(v);
    if (BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
  }
  return best;
}

// Train figures cross-fitted by subject: per train subject, `score(others, held)` on
// its LOSO streams (held) with what is learned on the other train subjects' (others),
// merged (a step learned and scored on the same frames looks better than it is).
template <typename Score>
PoseTally CrossFitted(const std::vector<StreamedSequence>& loso, Score score) {
  std::set<int> subjects;
  for (const StreamedSequence& s : loso) subjects.insert(s.seq->seq.subject);
  PoseTally tally;
  for (int held : subjects) {
    std::vector<StreamedSequence> others, mine;
    for (const StreamedSequence& s : loso) (s.seq->seq.subject == held ? mine : others).push_back(s);
    tally.Merge(score(others, mine));
  }
  return tally;
}

// The per-joint calibration of the average (PoseCalibration), its train figure
// cross-fitted: each train subject's frames corrected by the calibration learned on
// the other train subjects' (a calibration scored on the frames it was fitted to
// looks better than it is). The test row uses the one learned on all train frames.
// Returns the calibrated variant when BetterForP than `plain`'s row, else `plain`.
PoseVariant CalibrationRow(const PoseVariant& plain, const std::vector<StreamedSequence>& loso,
                           const std::vector<StreamedSequence>& test, const JointFusion& fusion,
                           std::vector<VariantRow>* rows) {
  PoseVariant v = plain;
  v.calibrate = true;
  v.name = "+ per-joint scale and offset of the average (least squares; train figures cross-fitted by subject)";
  const PoseTally train = CrossFitted(loso, [&](const std::vector<StreamedSequence>& fit,
                                                const std::vector<StreamedSequence>& held) {
    PoseVariant c = v;
    c.calibration = LearnCalibration(fit, plain);
    return ScoreVariant(held, c, fusion);
  });
  v.calibration = LearnCalibration(loso, plain);
  rows->push_back({v, train, ScoreVariant(test, v, fusion)});
  const PoseTally incumbent = ScoreVariant(loso, plain, fusion);
  return BetterForP(train, incumbent) ? v : plain;
}

// The nearest frames weighted by their feature distance (PoseRecipe::nearness_power
// 0.5, 1, 2, 4, 8); the best by BetterForP (`plain` unless one beats it).
template <typename Add>
PoseVariant NearnessRows(const PoseVariant& plain, std::vector<VariantRow>* rows, Add add) {
  PoseVariant best = plain;
  PoseTally best_tally = rows->back().train;
  for (const VariantRow& r : *rows) {
    if (r.v.top_k == plain.top_k && r.v.near_k == plain.near_k && r.v.keep == plain.keep && r.v.widen == plain.widen &&
        r.v.calibrate == plain.calibrate && r.v.nearness == 0 && !r.v.fuse) {
      best_tally = r.train;
    }
  }
  for (float power : {0.5f, 1.0f, 2.0f, 4.0f, 8.0f}) {
    char name[160];
    std::snprintf(name, sizeof name, "the chosen mean, nearest frames weighted by (nearest distance / distance)^%.1f",
                  static_cast<double>(power));
    PoseVariant v = plain;
    v.name = name, v.nearness = power;
    add(v);
    if (BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
  }
  return best;
}

// The chosen mean's candidates weighted by how well they agree with the live
// silhouette and depth (PoseRecipe::silhouette_tau_mm 10, 25, 50 mm), as a whole or
// per body part, in the chosen pool and in wider ones (the silhouette then chooses
// among more); the best by BetterForP (`plain` unless one beats it).
template <typename Add>
PoseVariant SilhouetteRows(const PoseVariant& plain, const SilhouetteParams& params, std::vector<VariantRow>* rows, Add add) {
  PoseVariant best = plain;
  PoseTally best_tally;
  for (const VariantRow& r : *rows) {
    if (r.v.name == plain.name) best_tally = r.train;
  }
  const std::pair<size_t, size_t> pools[] = {{plain.top_k, plain.near_k}, {8, 16}, {8, 32}};
  for (size_t i = 0; i < std::size(pools); ++i) {
    const auto [top, near] = pools[i];
    if (i > 0 && pools[i] == pools[0]) continue;  // a wider pool that is the chosen one
    for (bool per_part : {false, true}) {
      for (float tau : {10.0f, 25.0f, 50.0f}) {
        char name[200];
        std::snprintf(name, sizeof name, "the chosen mean%s, candidates weighted by silhouette agreement%s, exp(-cost / %.0f mm)",
                      i == 0 ? ""
                          : (" over the top-" + std::to_string(top) + " motions and " + std::to_string(near) + " nearest frames").c_str(),
                      per_part ? " per body part" : "", static_cast<double>(tau));
        PoseVariant v = plain;
        v.name = name, v.silhouette = tau, v.per_part = per_part, v.top_k = top, v.near_k = near;
        v.silhouette_params = params;
        add(v);
        if (BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
      }
    }
  }
  return best;
}

// The chosen mean's pools cut to the action the last N frames' best motions vote for
// (PoolWithinAction), N = 15, 30, 60 frames (0.5-2 s at 30 fps; the daemon can keep
// such a window) or the whole sequence so far (an upper reference: a person doing one
// action), chosen by BetterForP among the windows the daemon could use.
template <typename Add>
PoseVariant WithinActionRows(const PoseVariant& plain, std::vector<VariantRow>* rows, Add add) {
  PoseVariant best = plain;
  PoseTally best_tally = rows->back().train;
  for (const VariantRow& r : *rows) {
    if (r.v.name == plain.name) best_tally = r.train;
  }
  for (size_t window : {size_t{15}, size_t{30}, size_t{60}, size_t{100000}}) {
    PoseVariant v = plain;
    v.vote_window = window;
    v.name = window == 100000 ? "the chosen pool within the action the sequence so far votes for (reference)"
                              : "the chosen pool within the action the last " + std::to_string(window) +
                                    " frames' best motions vote for";
    add(v);
    if (window != 100000 && BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
  }
  return best;
}

// A fusion learned from train streams (LearnFusion with the chosen options).
using FusionLearner = std::function<JointFusion(const std::vector<StreamedSequence>&)>;

// The variant's train figures with fusion weights cross-fitted by subject: each train
// subject's streams fused with the weights `learn` gives on the other three.
PoseTally CrossFittedFusion(const std::vector<StreamedSequence>& loso, const PoseVariant& v, const FusionLearner& learn) {
  return CrossFitted(loso, [&](const std::vector<StreamedSequence>& fit, const std::vector<StreamedSequence>& held) {
    return ScoreVariant(held, v, learn(fit));
  });
}

// The fusion weights learned per camera axis (LearnFusion's per_axis), taken when
// their train figures, cross-fitted by subject, are BetterForP than *incumbent (the
// incoming weights' cross-fitted figures: more weights fit their own frames better, so
// in-sample figures cannot judge them). Adds its row; when taken, updates the chosen
// variant, fusion, *learn and *incumbent.
void PerAxisRows(const std::vector<StreamedSequence>& loso, const std::vector<StreamedSequence>& test, bool use_bias,
                 PoseVariant* chosen, JointFusion* fusion, FusionLearner* learn, PoseTally* incumbent,
                 std::vector<VariantRow>* rows, double* best, size_t* final_row) {
  const PoseVariant base = *chosen;
  FusionLearner per_axis = [base, use_bias](const std::vector<StreamedSequence>& s) {
    return LearnFusion(s, base, use_bias, true);
  };
  const JointFusion axis_fusion = per_axis(loso);
  PoseVariant v = *chosen;
  v.name = "+ fusion weights per camera axis (learned; train figures cross-fitted by subject)";
  rows->push_back({v, CrossFittedFusion(loso, v, per_axis), ScoreVariant(test, v, axis_fusion)});
  if (!BetterForP(rows->back().train, *incumbent)) return;
  *incumbent = rows->back().train;
  *fusion = axis_fusion;
  *learn = per_axis;
  *final_row = rows->size() - 1;
  *best = ScoreVariant(loso, v, axis_fusion).mpjpe_root();  // in-sample, as the smoothing rows are
  *chosen = v;
}

// The fusion weights re-chosen for p (LearnFusionForP from the weights `by_error`
// learns), taken when their train p, cross-fitted by subject (each train subject with
// weights learned on the other three), beats `incumbent`'s (the incoming weights'
// cross-fitted figures): both are cross-fitted, so the choice is not in-sample.
void ForPRows(const std::vector<StreamedSequence>& loso, const std::vector<StreamedSequence>& test,
              const FusionLearner& by_error, const PoseTally& incumbent, PoseVariant* chosen, JointFusion* fusion,
              std::vector<VariantRow>* rows, double* best, size_t* final_row) {
  const PoseVariant base = *chosen;
  FusionLearner for_p = [&by_error, base](const std::vector<StreamedSequence>& s) {
    return LearnFusionForP(s, base, by_error(s));
  };
  const JointFusion p_fusion = for_p(loso);
  PoseVariant v = *chosen;
  v.name = "+ fusion weights re-chosen for p (train figures cross-fitted by subject)";
  rows->push_back({v, CrossFittedFusion(loso, v, for_p), ScoreVariant(test, v, p_fusion)});
  if (rows->back().train.p() <= incumbent.p()) return;
  *fusion = p_fusion;
  *final_row = rows->size() - 1;
  *best = ScoreVariant(loso, v, p_fusion).mpjpe_root();  // in-sample, as the smoothing rows are
  *chosen = v;
}

// The pose variants of the ablation, each scored on the train subjects' leave-one-out
// streams and on the queries; k, fusion and smoothing chosen on the train streams only.
std::vector<VariantRow> PoseAblation(const std::vector<StreamedSequence>& loso, const std::vector<StreamedSequence>& test,
                                     const SilhouetteParams& silhouette, JointFusion* fusion, size_t* final_row) {
  std::vector<VariantRow> rows;
  auto add = [&](const PoseVariant& v) {
    rows.push_back({v, ScoreVariant(loso, v, *fusion), ScoreVariant(test, v, *fusion)});
    return rows.back().train.mpjpe_root();
  };
  double best = add({"retrieval: the best frame's skeleton, retargeted", 1, 0, false, 1.0f});
  for (size_t k : {3u, 5u, 8u, 12u, 16u}) {
    const double e = add({"mean of the top-" + std::to_string(k) + " motions' aligned frames", k, 0, false, 1.0f});
    if (e < best) best = e;
  }
  for (size_t n : {size_t{8}, size_t{16}, size_t{32}}) {
    for (size_t k : {size_t{0}, size_t{5}, size_t{8}}) {
      const std::string name = "mean of the " + std::to_string(n) + " nearest frames" +
                               (k ? " and the top-" + std::to_string(k) + " motions' aligned frames" : "");
      const double e = add({name, k, n, false, 1.0f});
      if (e < best) best = e;
    }
  }
  PoseVariant chosen{rows[0].v};
  for (const VariantRow& r : rows) {
    if (r.train.mpjpe_root() == best) chosen = r.v;
  }
  chosen = RobustAverageRows(chosen, &rows, add);
  chosen = WidenRows(chosen, loso, &rows, add);
  chosen = CalibrationRow(chosen, loso, test, *fusion, &rows);
  chosen = NearnessRows(chosen, &rows, add);
  chosen = SilhouetteRows(chosen, silhouette, &rows, add);
  chosen = WithinActionRows(chosen, &rows, add);
  chosen.name = "+ per-joint fusion with the live skeleton (on the best above)";
  chosen.fuse = true;
  *fusion = LearnFusion(loso, chosen, false);
  const JointFusion plain = *fusion;
  best = add(chosen);
  const double plain_error = best;
  *final_row = rows.size() - 1;
  *fusion = LearnFusion(loso, chosen, true);
  chosen.name = "+ the live joints' mean offset from the truth removed first (learned)";
  const double biased = add(chosen);
  if (biased < best) best = biased, *final_row = rows.size() - 1;
  else *fusion = plain;
  // The live skeleton as a difference from the candidates' own live skeletons of
  // enrollment (DifferentialLive), its weights learned the same way (no bias: the
  // difference already cancels it).
  PoseVariant diff = chosen;
  diff.name = "+ fusion with the live skeleton's difference from the candidates' enrollment skeletons instead (learned)";
  diff.differential = true;
  const JointFusion kept = *fusion;
  *fusion = LearnFusion(loso, diff, false);
  const double differential = add(diff);
  if (differential < best) best = differential, *final_row = rows.size() - 1, chosen = diff;
  else *fusion = kept;
  if (!chosen.differential) {
    const bool use_bias = biased < plain_error;
    const PoseVariant fused = chosen;
    FusionLearner learn = [fused, use_bias](const std::vector<StreamedSequence>& s) {
      return LearnFusion(s, fused, use_bias);
    };
    PoseVariant v = chosen;
    v.name = "(the fusion above, train figures cross-fitted by subject)";
    rows.push_back({v, CrossFittedFusion(loso, v, learn), ScoreVariant(test, v, *fusion)});
    PoseTally incumbent = rows.back().train;
    PerAxisRows(loso, test, use_bias, &chosen, fusion, &learn, &incumbent, &rows, &best, final_row);
    ForPRows(loso, test, learn, incumbent, &chosen, fusion, &rows, &best, final_row);
  }
  for (float a : {0.7f, 0.5f, 0.35f}) {
    char name[96];
    std::snprintf(name, sizeof name, "+ temporal smoothing, alpha %.2f", static_cast<double>(a));
    PoseVariant v = chosen;
    v.name = name;
    v.smooth = a;
    const double e = add(v);
    if (e < best) best = e, *final_row = rows.size() - 1;
  }
  // Hands and feet smoothed more than the rest (on the chosen row), chosen by
  // BetterForP like the averaging rows.
  const PoseVariant base = rows[*final_row].v;
  PoseTally best_tally = rows[*final_row].train;
  for (float a : {0.5f, 0.35f, 0.25f}) {
    if (a >= base.smooth) continue;
    char name[96];
    std::snprintf(name, sizeof name, "+ hands and feet smoothed with alpha %.2f", static_cast<double>(a));
    PoseVariant v = base;
    v.name = name;
    v.smooth_ext = a;
    add(v);
    if (BetterForP(rows.back().train, best_tally)) best_tally = rows.back().train, *final_row = rows.size() - 1;
  }
  return rows;
}

struct ShortlistRow {
  std::string name;
  ShortlistParams sp;
  ActionResult r;
  size_t exact_k = 7;  // bound-ordered searches (sp.max_motions 0): stop at the k-th best
};

std::vector<ShortlistRow> ShortlistAblation(const std::vector<const EvalSequence*>& train,
                                            const std::vector<const EvalSequence*>& test, const EvalConfig& cfg) {
  MatchSetup setup;
  BuildSetup(train, cfg.spec, cfg.db_live_skeleton, &setup);
  setup.steady_height = cfg.steady_height;
  const ShortlistRanking V = ShortlistRanking::kVotes, B = ShortlistRanking::kNearestBound;
  std::vector<ShortlistRow> rows{{"votes, k 8, 16 motions (before)", {8, 16, V}, {}},
                                 {"votes, k 64, 16 motions", {64, 16, V}, {}},
                                 {"nearest bound, k 8, 16 motions", {8, 16, B}, {}},
                                 {"nearest bound, k 32, 16 motions", {32, 16, B}, {}},
                                 {"nearest bound, k 64, 16 motions", {64, 16, B}, {}},
                                 {"nearest bound, k 64, 32 motions", {64, 32, B}, {}},
                                 {"nearest bound, k 64, 64 motions", {64, 64, B}, {}},
                                 {"nearest-bound-ordered search, k 64 (stops at bound >= 7th best)", {64, 0, B}, {}},
                                 {"nearest-bound-ordered search, k 16 / 1-NN (stops at bound >= best)", {16, 0, B}, {}, 1},
                                 {"nearest-bound-ordered search, k 32 / 1-NN (stops at bound >= best)", {32, 0, B}, {}, 1},
                                 {"nearest-bound-ordered search, k 64 / 1-NN (stops at bound >= best)", {64, 0, B}, {}, 1},
                                 {"exact row/column-bound search (no index; stops at bound >= 7th best)", {0, 0, B}, {}},
                                 {"exact row/column-bound search (no index; 1-NN, stops at bound >= best)", {0, 0, B}, {}, 1}};
  Progress progress("eval: shortlists", rows.size());
  std::vector<size_t> exhaustive;  // computed (and timed) once, for the first row
  for (size_t i = 0; i < rows.size(); ++i) {
    progress.Update(i, rows[i].name);
    rows[i].r = RecogniseActions(setup, test, rows[i].sp, nullptr, true, &exhaustive, rows[i].exact_k);
  }
  for (size_t i = 1; i < rows.size(); ++i) rows[i].r.seconds_full = rows[0].r.seconds_full;
  progress.Finish();
  return rows;
}

int RunEval(const std::vector<std::string>& args) {
  ArgParser p("eval", args);
  const std::string data = p.Option("--data", "");
  const std::string report = p.Option("--report", "");
  const std::string train_text = p.Option("--train-subjects", "1,3,5,7");
  const std::string test_text = p.Option("--test-subjects", "2,4,6,8");
  const std::string descriptor = p.Option("--descriptor", "body");
  // Defaults: chosen on the train subjects by leaving one out (the report says how).
  const std::string ranking = p.Option("--ranking", "bound");
  const std::string db_skeleton = p.Option("--db-skeleton", "live");
  EvalConfig cfg;
  cfg.spec = MatchingFeatureSpec();
  cfg.spec.weight = p.DoubleOption("--feature-weight", cfg.spec.weight);
  cfg.spec.body_weight = p.DoubleOption("--body-weight", cfg.spec.body_weight);
  cfg.spec.projection_weight = p.DoubleOption("--projection-weight", cfg.spec.projection_weight);
  cfg.pose_spec = cfg.spec;
  cfg.pose_spec.weight = p.DoubleOption("--pose-weight", 0);
  cfg.pose_spec.body_weight = p.DoubleOption("--pose-body-weight", 0);
  cfg.pose_spec.projection_weight = p.DoubleOption("--pose-projection-weight", -1);
  cfg.separate_pose = cfg.pose_spec.weight > 0 || cfg.pose_spec.body_weight > 0 || cfg.pose_spec.projection_weight >= 0;
  if (cfg.pose_spec.projection_weight < 0) cfg.pose_spec.projection_weight = cfg.spec.projection_weight;
  if (cfg.pose_spec.weight <= 0) cfg.pose_spec.weight = cfg.spec.weight;
  if (cfg.pose_spec.body_weight <= 0) cfg.pose_spec.body_weight = cfg.spec.body_weight;
  cfg.mp.window = static_cast<size_t>(p.IntOption("--window", 8));
  // The silhouette weights' parameters (SilhouetteParams' defaults unless given); the
  // candidates' fits are computed once with them and serve every variant.
  const SilhouetteParams sil;
  cfg.silhouette.front_tolerance_mm = static_cast<float>(p.DoubleOption("--silhouette-front", sil.front_tolerance_mm));
  cfg.silhouette.cover_radius_mm = static_cast<float>(p.DoubleOption("--silhouette-cover", sil.cover_radius_mm));
  cfg.silhouette.cap_mm = static_cast<float>(p.DoubleOption("--silhouette-cap", sil.cap_mm));
  cfg.silhouette.lower_legs = p.IntOption("--silhouette-feet", sil.lower_legs ? 1 : 0) != 0;
  cfg.mp.shortlist.max_motions = static_cast<size_t>(p.IntOption("--shortlist", 16));
  cfg.mp.shortlist.neighbours = static_cast<size_t>(p.IntOption("--neighbours", 64));
  cfg.action_sp = cfg.mp.shortlist;
  cfg.action_sp.max_motions = static_cast<size_t>(p.IntOption("--action-shortlist", 16));
  const long limit = p.IntOption("--limit", 0);
  const std::string cache = p.Option("--cache", "");
  const bool quick = p.Flag("--quick");
  cfg.steady_height = p.Option("--scale", "frame") == "steady";
  std::set<int> train_s, test_s;
  if (!ParseNumberList(train_text, 1, 99, &train_s) || !ParseNumberList(test_text, 1, 99, &test_s)) p.Error("subjects: expected numbers like 1,3,5");
  if (data.empty() || report.empty()) p.Error("--data DIR and --report OUTDIR are required");
  if (train_s.empty() || test_s.empty()) p.Error("--train-subjects and --test-subjects need a subject each at least");
  const char* const sets[] = {"paper", "both", "shape", "depth", "body"};
  const auto set_it = std::find(std::begin(sets), std::end(sets), descriptor);
  if (set_it == std::end(sets)) p.Error("--descriptor: paper, both, shape, depth or body");
  const FeatureSet chosen = static_cast<FeatureSet>(set_it - std::begin(sets));
  if (ranking != "votes" && ranking != "bound") p.Error("--ranking: votes or bound");
  cfg.mp.shortlist.ranking = ranking == "votes" ? ShortlistRanking::kVotes : ShortlistRanking::kNearestBound;
  cfg.action_sp.ranking = cfg.mp.shortlist.ranking;
  if (db_skeleton != "stored" && db_skeleton != "live") p.Error("--db-skeleton: stored or live");
  cfg.db_live_skeleton = db_skeleton == "live";
  cfg.spec.set = chosen;
  cfg.pose_spec.set = chosen;
  if (!p.Finish(0, 0)) return 2;
  std::set<int> both_sides = train_s;
  both_sides.insert(test_s.begin(), test_s.end());
  Result<std::vector<MsrSequence>> listed = ListMsrSequences(data, both_sides);
  if (!listed.ok()) {
    std::fprintf(stderr, "depthcap eval: %s\n", listed.status().ToString().c_str());
    return 1;
  }
  std::vector<MsrSequence> chosen_seqs = std::move(*listed);
  if (limit > 0 && chosen_seqs.size() > static_cast<size_t>(limit)) {
    std::vector<MsrSequence> thin;  // every n-th, so both sides keep sequences
    for (size_t i = 0; i < chosen_seqs.size(); i += chosen_seqs.size() / static_cast<size_t>(limit) + 1) thin.push_back(chosen_seqs[i]);
    chosen_seqs = thin;
  }
  const std::vector<EvalSequence> loaded = LoadOrCache(chosen_seqs, cache);
  std::vector<const EvalSequence*> train, test;
  size_t frames_read = 0, frames_kept = 0, test_read = 0, test_kept = 0, lost = 0, test_lost = 0;
  for (const EvalSequence& s : loaded) {
    frames_read += s.frames_read;
    frames_kept += s.frames.size();
    const size_t no_truth = static_cast<size_t>(
        std::count_if(s.frames.begin(), s.frames.end(), [](const EvalFrame& f) { return !HasEveryJoint(f.truth); }));
    lost += no_truth;
    if (train_s.count(s.seq.subject)) train.push_back(&s);
    else {
      test.push_back(&s);
      test_lost += no_truth;
      test_read += s.frames_read;
      test_kept += s.frames.size();
    }
  }
  // The live morphological skeleton alone (baseline 1).
  PoseTally morph;
  long morph_failed = 0;
  for (const EvalSequence* s : test) {
    for (const EvalFrame& f : s->frames) {
      if (f.has_morph) morph.Add(f.morph, f.truth);
      else ++morph_failed;
    }
  }
  // The feature ablation (each row adds to the one above), retrieval pose.
  std::vector<FeatureRun> runs;
  // The sets without projection terms first, then the chosen set with them (when
  // its projection weight is > 0).
  const bool with_projection = cfg.spec.projection_weight > 0;
  for (int v = 0; v <= static_cast<int>(chosen); ++v) {
    const bool last = v == static_cast<int>(chosen) && !with_projection;
    if (quick && !last) continue;
    FeatureSpec spec = cfg.spec;
    spec.set = static_cast<FeatureSet>(v);
    spec.projection_weight = 0;
    runs.push_back(RunFeatures(spec, cfg, train, test, true));
  }
  if (with_projection) runs.push_back(RunFeatures(cfg.spec, cfg, train, test, true));
  const FeatureRun& main = runs.back();
  // Plain DTW over every motion (no shortlist), streamed.
  MatchSetup setup;
  BuildSetup(train, cfg.spec, cfg.db_live_skeleton, &setup, cfg.pose());
  setup.steady_height = cfg.steady_height;
  std::vector<StreamedSequence> full_streams;
  if (!quick) {
    Progress progress("eval: plain DTW", test.size());
    for (size_t t = 0; t < test.size(); ++t) {
      progress.Update(t, test[t]->seq.name());
      MatcherParams mp = cfg.mp;
      mp.shortlist.max_motions = 0;
      full_streams.push_back(StreamSequence(*test[t], setup, false, mp, cfg.keep, cfg.keep_near));
    }
    progress.Finish();
  }
  std::vector<ActionResult> loso_actions, test_actions;
  std::vector<StreamedSequence> loso = LeaveOneSubjectOut(train, cfg, &loso_actions);
  AddSilhouetteFits(&loso, cfg.silhouette);
  AddSilhouetteFits(&runs.back().streams, cfg.silhouette);
  for (size_t n : kActionNeighbours) {
    ShortlistParams sp = cfg.action_sp;
    sp.neighbours = n;
    test_actions.push_back(RecogniseActions(setup, test, sp, &main.streams, false));
  }
  JointFusion fusion;
  size_t final_row = 0;
  const std::vector<VariantRow> pose_rows = PoseAblation(loso, main.streams, cfg.silhouette, &fusion, &final_row);
  const VariantRow& fin = pose_rows[final_row];
  const PoseTally full_pose = quick ? PoseTally{} : ScoreVariant(full_streams, fin.v, fusion);
  // The recipe the daemon ships (LearnedPoseRecipe: the constants, rounded) on the same streams.
  const PoseRecipe shipped = LearnedPoseRecipe();
  const PoseTally shipped_pose = ScoreVariant(main.streams, VariantOf(shipped, "shipped"), shipped.fusion);
  // The action rule with the best train LOSO accuracy: per neighbours value, the
  // shortlist's DTW 1-NN or k-NN vote (k 3, 5, 7); or the streaming votes.
  const char* const rules[] = {"DTW 1-NN", "DTW 3-NN vote", "DTW 5-NN vote", "DTW 7-NN vote", "streaming votes"};
  auto rule_acc = [](const std::vector<ActionResult>& a, int r) {
    const ActionResult& x = a[static_cast<size_t>(r / 5)];
    const int k = r % 5;
    return k == 0 ? x.acc_short() : k == 4 ? x.acc_votes() : x.acc_knn(static_cast<size_t>(k - 1));
  };
  const int rule_count = 5 * static_cast<int>(std::size(kActionNeighbours));
  int rule = 0;
  for (int r = 1; r < rule_count; ++r) {
    if (r % 5 == 4 && r > 4) continue;  // the streaming votes do not depend on the neighbours
    if (rule_acc(loso_actions, r) > rule_acc(loso_actions, rule)) rule = r;
  }
  const double final_acc = rule_acc(test_actions, rule);
  const std::vector<ShortlistRow> sl_rows = quick ? std::vector<ShortlistRow>{} : ShortlistAblation(train, test, cfg);
  // The report.
  std::string md = "# depthcap eval: MSR Action3D, cross-subject\n\n";
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "Train subjects %s (%zu sequences, the database), test subjects %s (%zu sequences). "
                "Frames with a segmented person: %zu of %zu (test: %zu of %zu); only those are scored, except %zu "
                "(test: %zu) whose ground truth is every joint at 0 (the tracker lost the person, mostly while "
                "bending): those are matched like the others but neither scored nor put in a database.\n"
                "Matching: streaming matcher (window %zu live frames, FLANN shortlist of %zu motions from %zu neighbours "
                "per frame, ranked by %s). Whole-sequence action recognition: %s. Database frames' skeleton terms from the %s skeleton. Root = torso (MSR spine). "
                "Non-descriptor feature weight %.2f (knees/feet/head x %.2f).\n"
                "Everything chosen (top-k, fusion weights, smoothing, the action rule) is chosen on the train subjects "
                "only, by leaving one train subject out (database: the other three); the test subjects are never used "
                "for a choice.\n\n",
                train_text.c_str(), train.size(), test_text.c_str(), test.size(), frames_kept, frames_read, test_kept,
                test_read, lost, test_lost, cfg.mp.window, cfg.mp.shortlist.max_motions, cfg.mp.shortlist.neighbours, ranking.c_str(),
                cfg.action_sp.max_motions == 0 ? "bound-ordered exact DTW search over every motion (NearestByBound)"
                                               : "FLANN shortlist + pruned DTW",
                cfg.db_live_skeleton ? "live morphological skeleton of enrollment (schema 3: MotionFrame::live)" : "stored output (ground truth)",
                cfg.spec.weight, cfg.spec.body_weight);
  md += buf;
  md += "## Features (each row adds to the one above); pose = the best frame's skeleton, retargeted\n\n";
  md += "| features | action acc. (full 1-NN DTW) | action acc. (index + pruned DTW, 1-NN) | action acc. (streaming votes) | "
        "shortlist recall | MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const FeatureRun& r : runs) {
    const PoseTally t = ScoreVariant(r.streams, pose_rows[0].v, fusion);
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f | %.3f | %.1f | %.1f | %.1f | %.1f |\n", r.name.c_str(),
                  r.actions.acc_full(), r.actions.acc_short(), r.actions.acc_votes(), r.actions.recall(), t.mpjpe_abs(),
                  t.mpjpe_root(), t.pck100(), t.p());
    md += buf;
  }
  md += "\n## Pose (features: " + main.name + ")\n\n| pose | train LOSO MPJPE root mm | train LOSO p % | "
        "MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|---|\n";
  for (const VariantRow& r : pose_rows) {
    std::snprintf(buf, sizeof buf, "| %s%s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", r.v.name.c_str(),
                  &r == &fin ? " **(chosen)**" : "", r.train.mpjpe_root(), r.train.p(), r.test.mpjpe_abs(),
                  r.test.mpjpe_root(), r.test.pck100(), r.test.p());
    md += buf;
  }
  std::snprintf(buf, sizeof buf, "\nChosen pose recipe (lib/pose/refine.h PoseRecipe): top_motions %zu, nearest_frames %zu, "
                "fuse %d, smooth_alpha %.2f, keep_share %.2f, widen_above_mm %.0f, extremity_alpha %.2f, calibrate %d, "
                "nearness_power %.1f, silhouette_tau_mm %.0f, silhouette_per_part %d.\n", fin.v.top_k, fin.v.near_k,
                fin.v.fuse ? 1 : 0, static_cast<double>(fin.v.smooth), static_cast<double>(fin.v.keep),
                static_cast<double>(fin.v.widen), static_cast<double>(fin.v.smooth_ext), fin.v.calibrate ? 1 : 0,
                static_cast<double>(fin.v.nearness), static_cast<double>(fin.v.silhouette), fin.v.per_part ? 1 : 0);
  md += buf;
  md += "\nFusion weights learned on the train subjects (leave one out): " + FusionText(fusion) + "\n";
  md += "\nThe chosen pose per test subject:\n\n| subject | frames | MPJPE root mm | PCK@100 % | p % | live skeleton alone: root mm | p % | "
        "retrieval floor (best database frame by the truth, every 4th frame): root mm | p % | "
        "truth's knees and feet read either way round: root mm | p % |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int subject : test_s) {
    std::vector<StreamedSequence> mine;
    for (const StreamedSequence& st : main.streams) {
      if (st.seq->seq.subject == subject) mine.push_back(st);
    }
    const PoseTally t = ScoreVariant(mine, fin.v, fusion);
    PoseTally alone;
    for (const EvalSequence* q : test) {
      if (q->seq.subject != subject) continue;
      for (const EvalFrame& f : q->frames) {
        if (f.has_morph) alone.Add(f.morph, f.truth);
      }
    }
    std::vector<const EvalSequence*> queries;
    for (const EvalSequence* q : test) {
      if (q->seq.subject == subject) queries.push_back(q);
    }
    const Floor floor = RetrievalFloor(setup, queries, 4);
    const PoseTally either = ScoreLegsEitherWay(mine, fin.v, fusion, t);
    std::snprintf(buf, sizeof buf, "| s%02d | %ld | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", subject,
                  t.frames, t.mpjpe_root(), t.pck100(), t.p(), alone.mpjpe_root(), alone.p(), floor.mean_mm, floor.p,
                  either.mpjpe_root(), either.p());
    md += buf;
  }
  const PoseTally either_all = ScoreLegsEitherWay(main.streams, fin.v, fusion, fin.test);
  std::snprintf(buf, sizeof buf, "| all | %ld | %.1f | %.1f | %.1f | | | | | %.1f | %.1f |\n", fin.test.frames,
                fin.test.mpjpe_root(), fin.test.pck100(), fin.test.p(), either_all.mpjpe_root(), either_all.p());
  md += buf;
  md += "\n## Action rule (features: " + main.name + ")\n\n| rule | train LOSO % | test % |\n|---|---|---|\n";
  for (int r = 0; r < rule_count; ++r) {
    if (r % 5 == 4 && r > 4) continue;
    const std::string name = r % 5 == 4 ? std::string(rules[4])
                                        : "shortlist (" + std::to_string(cfg.action_sp.max_motions) + " motions, k " +
                                              std::to_string(kActionNeighbours[r / 5]) + ") + " + rules[r % 5];
    md += "| " + name + (r == rule ? " **(chosen)**" : "") + " | " + Fmt("%.1f", rule_acc(loso_actions, r)) + " | " +
          Fmt("%.1f", rule_acc(test_actions, r)) + " |\n";
  }
  md += "\n## Baselines (features: " + main.name + ", pose: the chosen variant)\n\n| method | action acc. | MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|\n";
  PoseRow(&md, "shortlist + pruned DTW (ours)", Fmt("%.1f", final_acc), fin.test);
  PoseRow(&md, "the same with the daemon's LearnedPoseRecipe() constants", Fmt("%.1f", final_acc), shipped_pose);
  if (!quick) PoseRow(&md, "plain DTW over every motion, no shortlist", Fmt("%.1f", main.actions.acc_full()), full_pose);
  std::snprintf(buf, sizeof buf, "live morphological skeleton alone (failed on %ld frames, not scored)", morph_failed);
  PoseRow(&md, buf, "-", morph);
  if (!quick) {
    long same = 0, frames = 0, same_action = 0;
    for (size_t t = 0; t < full_streams.size(); ++t) {
      const StreamedSequence& a = main.streams[t];
      const StreamedSequence& b = full_streams[t];
      for (size_t i = 0, j = 0; i < a.frames.size() && j < b.frames.size();) {
        if (a.frames[i].index != b.frames[j].index) {
          (a.frames[i].index < b.frames[j].index ? i : j)++;
          continue;
        }
        ++frames;
        same += a.frames[i].motion == b.frames[j].motion;
        same_action += setup.db_action[a.frames[i].motion] == setup.db_action[b.frames[j].motion];
        ++i, ++j;
      }
    }
    std::snprintf(buf, sizeof buf,
                  "\nStreaming matcher (the daemon's path): the shortlist's best motion is the exhaustive one on "
                  "%.3f of %ld frames (same action: %.3f); pose as above (shortlist vs plain DTW rows).\n",
                  frames ? static_cast<double>(same) / static_cast<double>(frames) : 0.0, frames,
                  frames ? static_cast<double>(same_action) / static_cast<double>(frames) : 0.0);
    md += buf;
  }
  md += "\n## Shortlist: sequence-level recall of the exhaustive 1-NN (features: " + main.name + ")\n\n"
        "| shortlist | recall | action acc. | motions DTW'd per query | ms per query: exhaustive | ms per query: shortlist |\n|---|---|---|---|---|---|\n";
  for (const ShortlistRow& r : sl_rows) {
    const double n = r.r.queries ? static_cast<double>(r.r.queries) : 1.0;
    std::snprintf(buf, sizeof buf, "| %s | %.3f | %.1f | %.1f | %.1f | %.1f |\n", r.name.c_str(), r.r.recall(),
                  r.r.acc_short(), static_cast<double>(r.r.visited) / n, 1000 * r.r.seconds_full / n,
                  1000 * r.r.seconds_short / n);
    md += buf;
  }
  std::snprintf(buf, sizeof buf,
                "\nDTW work for the exhaustive 1-NN (features %s): %llu pairs, %llu pruned by LB_Kim, %llu by LB_Keogh, "
                "%llu abandoned, %llu cells.\n",
                main.name.c_str(), static_cast<unsigned long long>(main.actions.dtw.pairs),
                static_cast<unsigned long long>(main.actions.dtw.pruned_by_kim),
                static_cast<unsigned long long>(main.actions.dtw.pruned_by_keogh),
                static_cast<unsigned long long>(main.actions.dtw.abandoned),
                static_cast<unsigned long long>(main.actions.dtw.cells));
  md += buf;
  md += "\n## Per-action accuracy (shortlist + DTW)\n\n| action | right / total |\n|---|---|\n";
  const auto& confusion = main.actions.confusion;
  for (int a = 1; a <= 20; ++a) {
    int row = 0;
    for (int v : confusion[static_cast<size_t>(a)]) row += v;
    std::snprintf(buf, sizeof buf, "| %02d %s | %d / %d |\n", a, MsrActionName(a), confusion[static_cast<size_t>(a)][static_cast<size_t>(a)], row);
    md += buf;
  }
  md += "\n## Per-joint root-relative error, mm (ours, plain DTW, morphological, retrieval only)\n\n| joint | ours | plain DTW | morph | retrieval |\n|---|---|---|---|---|\n";
  for (size_t j = 0; j < kJointCount; ++j) {
    auto mean = [&](const PoseTally& t) { return t.joint_count[j] ? t.joint_sum[j] / static_cast<double>(t.joint_count[j]) : 0.0; };
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f | %.1f |\n", std::string(JointName(static_cast<Joint>(j))).c_str(),
                  mean(fin.test), mean(full_pose), mean(morph), mean(pose_rows[0].test));
    md += buf;
  }
  md += "\nPlots: confusion.png (rows: true action 1-20, columns: predicted, 0 = none; darker = larger share), "
        "error_cdf.png (share of frames vs root-relative mean joint error 0-450 mm; red ours, green plain DTW, "
        "blue morphological, orange retrieval only; grey line 150 mm), joint_error.png (per joint in the order above, "
        "same colours; grid every 50 mm).\n";
  const std::vector<const PoseTally*> tallies{&fin.test, &full_pose, &morph, &pose_rows[0].test};
  std::error_code made;
  std::filesystem::create_directories(report, made);  // a missing OUTDIR is made, not an error
  bool ok = WritePng(report + "/confusion.png", ConfusionImage(confusion)) &&
            WritePng(report + "/error_cdf.png", CdfImage(tallies)) && WritePng(report + "/joint_error.png", JointImage(tallies));
  const Status s = WriteFileAtomically(report + "/report.md", std::vector<uint8_t>(md.begin(), md.end()));
  if (!s.ok()) {
    std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
    ok = false;
  }
  std::fputs(md.c_str(), stdout);
  std::printf("action accuracy: %.1f%% | p: %.1f%% | mpjpe-root: %.1f mm | pck@100: %.1f%%\n", final_acc, fin.test.p(),
              fin.test.mpjpe_root(), fin.test.pck100());
  return ok ? 0 : 1;
}

const CommandRegistration kEval{"eval",
                                "--data DIR --report OUTDIR [--train-subjects 1,3,5,7] [--test-subjects 2,4,6,8] "
                                "[--descriptor paper|both|shape|depth|body] [--feature-weight W] [--body-weight W] [--projection-weight W] "
                                "[--pose-weight W] [--pose-body-weight W] [--pose-projection-weight W] "
                                "[--window N] [--shortlist N] [--neighbours K] [--ranking votes|bound] "
                                "[--action-shortlist N (0: exact search)] [--db-skeleton live|stored] [--scale frame|steady] "
                                "[--silhouette-front MM] [--silhouette-cover MM] [--silhouette-cap MM] [--silhouette-feet 0|1] "
                                "[--limit N] [--cache FILE] [--quick]",
                                "action recognition and joint error of the matcher on MSR Action3D", RunEval};

}  // namespace
}  // namespace depthcap::app
