// depthcap eval: the whole matching pipeline on MSR Action3D, cross-subject. The
// database is built in memory from the train subjects (segment + descriptor +
// ground-truth skeletons, as enrollment does); every test sequence is matched:
// action recognition (the whole sequence, 1-NN by DTW: the paper's protocol) and the
// per-frame skeleton of the streaming matcher, retargeted onto the live person,
// against the ground truth. Writes OUTDIR/report.md and PNG plots.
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
#include <future>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/eval_features.h"
#include "lib/descriptor/descriptor.h"
#include "lib/enroll/enroll.h"
#include "lib/image/png.h"
#include "lib/image/rgb_image.h"
#include "lib/io/msr_action3d.h"
#include "lib/match/dtw.h"
#include "lib/match/feature_database.h"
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
    f.stats = ToStoredStats(person->stats);
    f.truth = MsrToSkeleton((*truth)[i], frame.intrinsics);
    const Result<Skeleton> morph = MorphologicalSkeleton(frame, person->mask);
    f.has_morph = morph.ok();
    if (morph.ok()) f.morph = *morph;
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

struct PoseTally {
  double abs_sum = 0, root_sum = 0;
  long frames = 0, right = 0, joints = 0, pck = 0;
  std::array<double, kJointCount> joint_sum{};
  std::array<long, kJointCount> joint_count{};
  std::vector<float> frame_errors;  // root-relative, mm

  void Add(const Skeleton& out, const Skeleton& truth) {
    const Point3 ro = out[Joint::kTorso].position, rt = truth[Joint::kTorso].position;
    double abs_frame = 0, root_frame = 0;
    int n_abs = 0, n_root = 0;
    for (size_t j = 0; j < kJointCount; ++j) {
      const Point3 a = out.joints[j].position, b = truth.joints[j].position;
      abs_frame += std::sqrt(std::pow(a.x - b.x, 2) + std::pow(a.y - b.y, 2) + std::pow(a.z - b.z, 2));
      ++n_abs;
      if (j == static_cast<size_t>(Joint::kTorso)) continue;
      const double e = std::sqrt(std::pow((a.x - ro.x) - (b.x - rt.x), 2) + std::pow((a.y - ro.y) - (b.y - rt.y), 2) +
                                 std::pow((a.z - ro.z) - (b.z - rt.z), 2));
      root_frame += e;
      ++n_root;
      joint_sum[j] += e;
      ++joint_count[j];
      pck += e <= 100.0;
      ++joints;
    }
    abs_sum += abs_frame / n_abs;
    root_sum += root_frame / n_root;
    right += root_frame / n_root <= 150.0;
    frame_errors.push_back(static_cast<float>(root_frame / n_root));
    ++frames;
  }
  double mpjpe_abs() const { return frames ? abs_sum / static_cast<double>(frames) : 0; }
  double mpjpe_root() const { return frames ? root_sum / static_cast<double>(frames) : 0; }
  double p() const { return frames ? 100.0 * static_cast<double>(right) / static_cast<double>(frames) : 0; }
  double pck100() const { return joints ? 100.0 * static_cast<double>(pck) / static_cast<double>(joints) : 0; }
};

struct VariantResult {
  std::string name;
  double accuracy_full = 0, accuracy_short = 0, recall = 0;
  std::vector<std::vector<int>> confusion;  // [truth][predicted], shortlist path
  PoseTally pose, pose_full;
  bool has_full_pose = false;
  DtwStats dtw;
};

struct EvalConfig {
  double weight = 1.0;
  size_t window = 8;
  ShortlistParams shortlist{8, 16};
  FuseParams fuse{0.0f, 200.0f};
};

FeatureDatabase BuildDatabase(const std::vector<const EvalSequence*>& train, FeatureSet set, const EvalConfig& cfg) {
  FeatureDatabase db;
  for (const EvalSequence* s : train) {
    std::vector<uint16_t> values;
    for (const EvalFrame& f : s->frames) {
      const std::vector<uint16_t> v = FrameFeatures(f, set, cfg.weight, kFy);
      db.dim = v.size();
      values.insert(values.end(), v.begin(), v.end());
    }
    if (!s->frames.empty()) db.AddMotion(values, s->frames.size());
  }
  return db;
}

// Streams a test sequence through the matcher; adds each frame's retargeted skeleton.
void ScorePose(const EvalSequence& test, FeatureSet set, const FeatureDatabase& db,
               const std::vector<const EvalFrame*>& db_frames, const FrameIndex* index, const MatcherParams& mp,
               const EvalConfig& cfg, PoseTally* tally) {
  StreamingMatcher matcher(&db, index, mp);
  const Intrinsics k = Intrinsics::KinectV1(kMsrWidth, kMsrHeight);
  for (const EvalFrame& f : test.frames) {
    const std::vector<uint16_t> v = FrameFeatures(f, set, cfg.weight, kFy);
    const MatchResult r = matcher.Push(v.data());
    if (!r.matched) continue;
    const EvalFrame& m = *db_frames[db.motions[r.motion].first + r.frame];
    Skeleton out = Retarget(m.truth, AnchorOf(m.stats, kFy), AnchorOf(f.stats, kFy), k);
    if (f.has_morph) out = Fuse(out, f.morph, k, cfg.fuse);
    tally->Add(out, f.truth);
  }
}

VariantResult EvaluateVariant(FeatureSet set, const std::vector<const EvalSequence*>& train,
                              const std::vector<const EvalSequence*>& test, const EvalConfig& cfg, bool full_pose) {
  VariantResult res;
  res.name = FeatureSetName(set);
  const FeatureDatabase db = BuildDatabase(train, set, cfg);
  std::vector<const EvalFrame*> db_frames;
  std::vector<int> db_action;
  for (const EvalSequence* s : train) {
    if (s->frames.empty()) continue;
    for (const EvalFrame& f : s->frames) db_frames.push_back(&f);
    db_action.push_back(s->seq.action);
  }
  FrameIndex index;
  index.Build(db.values.data(), db.frame_count(), db.dim);
  std::vector<SequenceView> all;
  for (size_t k = 0; k < db.motions.size(); ++k) all.push_back(db.motion(k));
  res.confusion.assign(21, std::vector<int>(21, 0));
  DtwWorkspace ws;
  long right_full = 0, right_short = 0, recalled = 0, queries = 0;
  Progress progress(std::string("eval: ") + res.name, test.size());
  for (size_t t = 0; t < test.size(); ++t) {
    progress.Update(t, test[t]->seq.name());
    const EvalSequence& q = *test[t];
    if (q.frames.empty()) continue;
    std::vector<uint16_t> values;
    for (const EvalFrame& f : q.frames) {
      const std::vector<uint16_t> v = FrameFeatures(f, set, cfg.weight, kFy);
      values.insert(values.end(), v.begin(), v.end());
    }
    const SequenceView query{values.data(), q.frames.size(), db.dim};
    uint64_t d = 0;
    const size_t best = NearestByDtw(query, all, kNoBand, &d, &ws, &res.dtw);
    std::vector<uint32_t> shortlist;
    Shortlist(index, db, query, cfg.shortlist, &shortlist);
    std::vector<SequenceView> cands;
    for (uint32_t k : shortlist) cands.push_back(all[k]);
    const size_t pick = NearestByDtw(query, cands, kNoBand, &d, &ws);
    const int predicted = pick < cands.size() ? db_action[shortlist[pick]] : 0;
    ++queries;
    right_full += best < all.size() && db_action[best] == q.seq.action;
    right_short += predicted == q.seq.action;
    recalled += std::find(shortlist.begin(), shortlist.end(), best) != shortlist.end();
    ++res.confusion[static_cast<size_t>(q.seq.action)][static_cast<size_t>(predicted)];
    MatcherParams mp;
    mp.window = cfg.window;
    mp.shortlist = cfg.shortlist;
    ScorePose(q, set, db, db_frames, &index, mp, cfg, &res.pose);
    if (full_pose) {
      mp.shortlist.max_motions = 0;
      ScorePose(q, set, db, db_frames, nullptr, mp, cfg, &res.pose_full);
      res.has_full_pose = true;
    }
  }
  progress.Finish();
  const double n = queries > 0 ? static_cast<double>(queries) : 1.0;
  res.accuracy_full = 100.0 * static_cast<double>(right_full) / n;
  res.accuracy_short = 100.0 * static_cast<double>(right_short) / n;
  res.recall = static_cast<double>(recalled) / n;
  return res;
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

int RunEval(const std::vector<std::string>& args) {
  ArgParser p("eval", args);
  const std::string data = p.Option("--data", "");
  const std::string report = p.Option("--report", "");
  const std::string train_text = p.Option("--train-subjects", "1,3,5,7");
  const std::string test_text = p.Option("--test-subjects", "2,4,6,8");
  const std::string descriptor = p.Option("--descriptor", "paper");
  EvalConfig cfg;
  cfg.weight = p.DoubleOption("--feature-weight", 1.0);
  cfg.window = static_cast<size_t>(p.IntOption("--window", 8));
  cfg.shortlist.max_motions = static_cast<size_t>(p.IntOption("--shortlist", 16));
  cfg.shortlist.neighbours = static_cast<size_t>(p.IntOption("--neighbours", 8));
  cfg.fuse.live_weight = static_cast<float>(p.DoubleOption("--fuse", 0.0));
  const long limit = p.IntOption("--limit", 0);
  std::set<int> train_s, test_s;
  if (!ParseNumberList(train_text, 1, 99, &train_s) || !ParseNumberList(test_text, 1, 99, &test_s)) p.Error("subjects: expected numbers like 1,3,5");
  if (data.empty() || report.empty()) p.Error("--data DIR and --report OUTDIR are required");
  if (train_s.empty() || test_s.empty()) p.Error("--train-subjects and --test-subjects need a subject each at least");
  FeatureSet chosen = FeatureSet::kPaper;
  if (descriptor == "paper") chosen = FeatureSet::kPaper;
  else if (descriptor == "both") chosen = FeatureSet::kBothSigns;
  else if (descriptor == "shape") chosen = FeatureSet::kShape;
  else if (descriptor == "depth") chosen = FeatureSet::kSkeleton;
  else p.Error("--descriptor: paper, both, shape or depth");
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
  const std::vector<EvalSequence> loaded = LoadAll(chosen_seqs);
  std::vector<const EvalSequence*> train, test;
  size_t frames_read = 0, frames_kept = 0, test_read = 0, test_kept = 0;
  for (const EvalSequence& s : loaded) {
    frames_read += s.frames_read;
    frames_kept += s.frames.size();
    if (train_s.count(s.seq.subject)) train.push_back(&s);
    else {
      test.push_back(&s);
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
  std::vector<VariantResult> results;
  for (int v = 0; v <= static_cast<int>(chosen); ++v) {
    const FeatureSet set = static_cast<FeatureSet>(v);
    results.push_back(EvaluateVariant(set, train, test, cfg, set == chosen));
  }
  const VariantResult& main = results.back();
  // The report.
  std::string md = "# depthcap eval: MSR Action3D, cross-subject\n\n";
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "Train subjects %s (%zu sequences, the database), test subjects %s (%zu sequences). "
                "Frames with a segmented person: %zu of %zu (test: %zu of %zu); only those are scored.\n"
                "Pose: streaming matcher (window %zu live frames, FLANN shortlist of %zu motions from %zu neighbours "
                "per frame), the matched frame's ground-truth skeleton retargeted onto the live person "
                "(centroid, height), fused with the live skeleton at weight %.2f. Root = torso (MSR spine). "
                "Non-descriptor feature weight %.2f.\n\n",
                train_text.c_str(), train.size(), test_text.c_str(), test.size(), frames_kept, frames_read, test_kept,
                test_read, cfg.window, cfg.shortlist.max_motions, cfg.shortlist.neighbours,
                static_cast<double>(cfg.fuse.live_weight), cfg.weight);
  md += buf;
  md += "## Ablation (each row adds to the one above)\n\n";
  md += "| features | action acc. (full 1-NN DTW) | action acc. (shortlist + pruned DTW) | shortlist recall | "
        "MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|---|---|\n";
  for (const VariantResult& r : results) {
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.3f | %.1f | %.1f | %.1f | %.1f |\n", r.name.c_str(),
                  r.accuracy_full, r.accuracy_short, r.recall, r.pose.mpjpe_abs(), r.pose.mpjpe_root(),
                  r.pose.pck100(), r.pose.p());
    md += buf;
  }
  md += "\n## Baselines (features: " + main.name + ")\n\n| method | action acc. | MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|\n";
  std::snprintf(buf, sizeof buf, "%.1f", main.accuracy_short);
  PoseRow(&md, "shortlist + pruned DTW (ours)", buf, main.pose);
  std::snprintf(buf, sizeof buf, "%.1f", main.accuracy_full);
  if (main.has_full_pose) PoseRow(&md, "plain DTW over every motion, no shortlist", buf, main.pose_full);
  std::snprintf(buf, sizeof buf, "live morphological skeleton alone (failed on %ld frames, not scored)", morph_failed);
  PoseRow(&md, buf, "-", morph);
  std::snprintf(buf, sizeof buf,
                "\nDTW work for the exhaustive 1-NN (features %s): %llu pairs, %llu pruned by LB_Kim, %llu by LB_Keogh, "
                "%llu abandoned, %llu cells.\n",
                main.name.c_str(), static_cast<unsigned long long>(main.dtw.pairs),
                static_cast<unsigned long long>(main.dtw.pruned_by_kim),
                static_cast<unsigned long long>(main.dtw.pruned_by_keogh),
                static_cast<unsigned long long>(main.dtw.abandoned), static_cast<unsigned long long>(main.dtw.cells));
  md += buf;
  md += "\n## Per-action accuracy (shortlist path)\n\n| action | right / total |\n|---|---|\n";
  for (int a = 1; a <= 20; ++a) {
    int row = 0;
    for (int v : main.confusion[static_cast<size_t>(a)]) row += v;
    std::snprintf(buf, sizeof buf, "| %02d %s | %d / %d |\n", a, MsrActionName(a), main.confusion[static_cast<size_t>(a)][static_cast<size_t>(a)], row);
    md += buf;
  }
  md += "\n## Per-joint root-relative error, mm (ours, plain DTW, morphological)\n\n| joint | ours | plain DTW | morph |\n|---|---|---|---|\n";
  for (size_t j = 0; j < kJointCount; ++j) {
    auto mean = [&](const PoseTally& t) { return t.joint_count[j] ? t.joint_sum[j] / static_cast<double>(t.joint_count[j]) : 0.0; };
    std::snprintf(buf, sizeof buf, "| %s | %.1f | %.1f | %.1f |\n", std::string(JointName(static_cast<Joint>(j))).c_str(),
                  mean(main.pose), mean(main.pose_full), mean(morph));
    md += buf;
  }
  md += "\nPlots: confusion.png (rows: true action 1-20, columns: predicted, 0 = none; darker = larger share), "
        "error_cdf.png (share of frames vs root-relative mean joint error 0-450 mm; red ours, green plain DTW, "
        "blue morphological; grey line 150 mm), joint_error.png (per joint in the order above, same colours; "
        "grid every 50 mm).\n";
  const std::vector<const PoseTally*> tallies{&main.pose, &main.pose_full, &morph};
  bool ok = WritePng(report + "/confusion.png", ConfusionImage(main.confusion)) &&
            WritePng(report + "/error_cdf.png", CdfImage(tallies)) && WritePng(report + "/joint_error.png", JointImage(tallies));
  const Status s = WriteFileAtomically(report + "/report.md", std::vector<uint8_t>(md.begin(), md.end()));
  if (!s.ok()) {
    std::fprintf(stderr, "depthcap eval: %s\n", s.ToString().c_str());
    ok = false;
  }
  std::fputs(md.c_str(), stdout);
  std::printf("action accuracy: %.1f%% | p: %.1f%% | mpjpe-root: %.1f mm\n", main.accuracy_short, main.pose.p(),
              main.pose.mpjpe_root());
  return ok ? 0 : 1;
}

const CommandRegistration kEval{"eval",
                                "--data DIR --report OUTDIR [--train-subjects 1,3,5,7] [--test-subjects 2,4,6,8] "
                                "[--descriptor paper|both|shape|depth] [--feature-weight W] [--window N] "
                                "[--shortlist N] [--neighbours K] [--fuse W] [--limit N]",
                                "action recognition and joint error of the matcher on MSR Action3D", RunEval};

}  // namespace
}  // namespace depthcap::app
