#include "app/depthcap/eval_pose.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "lib/io/msr_action3d.h"
#include "lib/pose/retarget.h"

namespace depthcap::app {
namespace {

constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);
const Intrinsics kK = Intrinsics::KinectV1(kMsrWidth, kMsrHeight);

Point3 Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double Dist(const Point3& a, const Point3& b) {
  const Point3 d = Sub(a, b);
  return std::sqrt(static_cast<double>(d.x) * d.x + static_cast<double>(d.y) * d.y + static_cast<double>(d.z) * d.z);
}

// A database frame's live skeleton of enrollment placed like its output skeleton
// (confidences 0 when it has none).
Skeleton EnrolledLive(const EvalFrame& db, const PersonAnchor& from, const PersonAnchor& to) {
  if (db.has_morph) return Retarget(db.morph, from, to, kK);
  Skeleton none;
  for (JointState& j : none.joints) j.confidence = 0;
  return none;
}

// The frame's silhouette for RefinePose: the fits computed beforehand
// (AddSilhouetteFits), else (RefinePose falls back) the view.
SilhouetteEvidence EvidenceOf(const StreamedFrame& f) { return {&f.frame->view, &f.top_fit, &f.near_fit}; }

}  // namespace

void AddSilhouetteFits(std::vector<StreamedSequence>* streams, const SilhouetteParams& params) {
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < streams->size(); i = next++) {
      for (StreamedFrame& f : (*streams)[i].frames) {
        f.top_fit.clear(), f.near_fit.clear();
        for (const Skeleton& s : f.top) f.top_fit.push_back(FitSilhouette(s, f.frame->view, kK, params));
        for (const Skeleton& s : f.near) f.near_fit.push_back(FitSilhouette(s, f.frame->view, kK, params));
      }
    }
  };
  std::thread other(worker);
  worker();
  other.join();
}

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
    abs_frame += Dist(a, b);
    if (j == kRoot) continue;
    const double e = Dist(Sub(a, ro), Sub(b, rt));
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

std::vector<uint16_t> LiveFeatures(const EvalFrame& f, const FeatureSpec& spec) {
  const std::vector<uint16_t>* fd = spec.set == FeatureSet::kPaper ? &f.fd_paper : &f.fd_both;
  return FrameFeatures({fd, f.stats, f.has_morph ? &f.morph : nullptr, &f.fd_proj}, spec);
}

namespace {

// The frames of `s` a database holds: those whose truth has every joint, as
// enrollment keeps them (lib/enroll/enroll.h: a lost tracker gives no pose).
std::vector<const EvalFrame*> EnrolledFrames(const EvalSequence& s) {
  std::vector<const EvalFrame*> out;
  for (const EvalFrame& f : s.frames) {
    if (HasEveryJoint(f.truth)) out.push_back(&f);
  }
  return out;
}

// The feature database of `train` for `spec`.
FeatureDatabase DatabaseOf(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec, bool db_live_skeleton) {
  FeatureDatabase db;
  db.dim = FeatureDim(spec, 16);
  for (const EvalSequence* s : train) {
    const std::vector<const EvalFrame*> frames = EnrolledFrames(*s);
    if (frames.empty()) continue;
    std::vector<uint16_t> values;
    for (const EvalFrame* f : frames) {
      const std::vector<uint16_t>* fd = spec.set == FeatureSet::kPaper ? &f->fd_paper : &f->fd_both;
      const Skeleton* sk = db_live_skeleton ? (f->has_morph ? &f->morph : nullptr) : &f->truth;
      const std::vector<uint16_t> v = FrameFeatures({fd, f->stats, sk, &f->fd_proj}, spec);
      values.insert(values.end(), v.begin(), v.end());
    }
    db.AddMotion(values, frames.size());
  }
  return db;
}

}  // namespace

void BuildSetup(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec, bool db_live_skeleton,
                MatchSetup* out, const FeatureSpec* pose_spec) {
  out->spec = spec;
  out->db_live_skeleton = db_live_skeleton;
  out->db = DatabaseOf(train, spec, db_live_skeleton);
  for (const EvalSequence* s : train) {
    const std::vector<const EvalFrame*> frames = EnrolledFrames(*s);
    if (frames.empty()) continue;
    out->db_frames.insert(out->db_frames.end(), frames.begin(), frames.end());
    std::vector<float> heights;
    for (const EvalFrame* f : frames) heights.push_back(AnchorOf(f->stats, spec.fy).height_mm);
    std::nth_element(heights.begin(), heights.begin() + static_cast<long>(heights.size() / 2), heights.end());
    out->db_height.insert(out->db_height.end(), frames.size(), heights[heights.size() / 2]);
    out->db_action.push_back(s->seq.action);
  }
  out->index.Build(out->db.values.data(), out->db.frame_count(), out->db.dim);
  out->separate_pose = pose_spec != nullptr;
  if (pose_spec) {
    out->pose_spec = *pose_spec;
    out->pose_db = DatabaseOf(train, *pose_spec, db_live_skeleton);
    out->pose_index.Build(out->pose_db.values.data(), out->pose_db.frame_count(), out->pose_db.dim);
  }
}

StreamedSequence StreamSequence(const EvalSequence& test, const MatchSetup& setup, bool use_index,
                                const MatcherParams& mp, size_t keep, size_t keep_near) {
  StreamedSequence out;
  out.seq = &test;
  StreamingMatcher matcher(&setup.db, use_index ? &setup.index : nullptr, mp);
  const double fy = setup.spec.fy;
  std::map<int, int> votes;
  std::vector<float> heights;  // the live person's so far (causal)
  for (const EvalFrame& f : test.frames) {
    PersonAnchor live = AnchorOf(f.stats, fy);
    heights.push_back(live.height_mm);
    if (setup.steady_height) {
      std::vector<float> h(heights.end() - static_cast<long>(std::min<size_t>(heights.size(), 45)), heights.end());
      std::nth_element(h.begin(), h.begin() + static_cast<long>(h.size() / 2), h.end());
      live.height_mm = h[h.size() / 2];
    }
    auto anchor_of = [&](size_t db_frame) {
      PersonAnchor a = AnchorOf(setup.db_frames[db_frame]->stats, fy);
      if (setup.steady_height) a.height_mm = setup.db_height[db_frame];
      return a;
    };
    const std::vector<uint16_t> v = LiveFeatures(f, setup.spec);
    const MatchResult r = matcher.Push(v.data());
    if (!r.matched) continue;
    StreamedFrame sf;
    sf.frame = &f;
    sf.motion = r.motion;
    sf.action = setup.db_action[r.motion];
    sf.index = static_cast<size_t>(&f - test.frames.data());
    for (const MatchResult& c : matcher.ranked()) {
      if (sf.top.size() >= keep) break;
      const size_t at = setup.db.motions[c.motion].first + c.frame;
      sf.top.push_back(Retarget(setup.db_frames[at]->truth, anchor_of(at), live, kK));
      sf.cost.push_back(c.cost);
      sf.top_action.push_back(setup.db_action[c.motion]);
      sf.top_live.push_back(EnrolledLive(*setup.db_frames[at], anchor_of(at), live));
    }
    std::vector<uint32_t> found(keep_near);
    std::vector<uint64_t> dist(keep_near);
    const std::vector<uint16_t> pv = setup.separate_pose ? LiveFeatures(f, setup.pose_spec) : std::vector<uint16_t>{};
    const size_t got = setup.separate_pose ? setup.pose_index.Knn(pv.data(), keep_near, found.data(), dist.data())
                                           : setup.index.Knn(v.data(), keep_near, found.data(), dist.data());
    for (size_t i = 0; i < got; ++i) {
      sf.near.push_back(Retarget(setup.db_frames[found[i]]->truth, anchor_of(found[i]), live, kK));
      sf.near_dist.push_back(dist[i]);
      sf.near_action.push_back(setup.db_action[setup.db.motion_of[found[i]]]);
      sf.near_live.push_back(EnrolledLive(*setup.db_frames[found[i]], anchor_of(found[i]), live));
    }
    ++votes[setup.db_action[r.motion]];
    out.frames.push_back(std::move(sf));
  }
  int best = 0;
  for (const auto& [action, n] : votes) {
    if (n > best) best = n, out.voted_action = action;
  }
  return out;
}

namespace {

// f's pools cut to `action`'s candidates (unchanged when none is of it).
void CutToAction(int action, StreamedFrame* f) {
  StreamedFrame cut = *f;
  cut.top.clear(), cut.cost.clear(), cut.top_action.clear(), cut.top_live.clear(), cut.top_fit.clear();
  cut.near.clear(), cut.near_dist.clear(), cut.near_action.clear(), cut.near_live.clear(), cut.near_fit.clear();
  const bool top_fits = f->top_fit.size() == f->top.size(), near_fits = f->near_fit.size() == f->near.size();
  for (size_t i = 0; i < f->top.size(); ++i) {
    if (f->top_action[i] != action) continue;
    cut.top.push_back(f->top[i]), cut.cost.push_back(f->cost[i]), cut.top_action.push_back(action);
    cut.top_live.push_back(f->top_live[i]);
    if (top_fits) cut.top_fit.push_back(f->top_fit[i]);
  }
  for (size_t i = 0; i < f->near.size(); ++i) {
    if (f->near_action[i] != action) continue;
    cut.near.push_back(f->near[i]), cut.near_dist.push_back(f->near_dist[i]), cut.near_action.push_back(action);
    cut.near_live.push_back(f->near_live[i]);
    if (near_fits) cut.near_fit.push_back(f->near_fit[i]);
  }
  if (cut.top.empty() && cut.near.empty()) return;
  if (cut.top.empty()) {
    cut.top = f->top, cut.cost = f->cost, cut.top_action = f->top_action, cut.top_live = f->top_live;
    cut.top_fit = f->top_fit;
  }
  *f = std::move(cut);
}

// The streams a variant is scored and learned on: `all`, or with a vote window, their
// pools cut to the voted action (kept in *pooled).
const std::vector<StreamedSequence>& StreamsOf(const std::vector<StreamedSequence>& all, const PoseVariant& v,
                                               std::vector<StreamedSequence>* pooled) {
  if (v.vote_window == 0) return all;
  *pooled = PoolWithinAction(all, v.vote_window);
  return *pooled;
}

}  // namespace

std::vector<StreamedSequence> PoolWithinAction(const std::vector<StreamedSequence>& streams, size_t window) {
  std::vector<StreamedSequence> out = streams;
  for (StreamedSequence& s : out) {
    std::map<int, size_t> votes;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      ++votes[s.frames[i].action];
      if (i >= window) --votes[s.frames[i - window].action];
      int voted = s.frames[i].action;
      size_t most = votes[voted];
      for (const auto& [action, n] : votes) {
        if (n > most) most = n, voted = action;
      }
      CutToAction(voted, &s.frames[i]);
    }
  }
  return out;
}

PoseRecipe RecipeOf(const PoseVariant& v, const JointFusion& fusion) {
  PoseRecipe r;
  r.top_motions = v.top_k, r.nearest_frames = v.near_k, r.fuse = v.fuse, r.fusion = fusion;
  r.smooth_alpha = v.smooth, r.keep_share = v.keep, r.widen_above_mm = v.widen, r.extremity_alpha = v.smooth_ext;
  r.calibrate = v.calibrate, r.calibration = v.calibration, r.nearness_power = v.nearness;
  r.silhouette_tau_mm = v.silhouette, r.silhouette_per_part = v.per_part, r.silhouette = v.silhouette_params;
  return r;
}

PoseVariant VariantOf(const PoseRecipe& r, const std::string& name) {
  PoseVariant v;
  v.name = name, v.top_k = r.top_motions, v.near_k = r.nearest_frames, v.fuse = r.fuse, v.smooth = r.smooth_alpha;
  v.keep = r.keep_share, v.widen = r.widen_above_mm, v.smooth_ext = r.extremity_alpha;
  v.calibrate = r.calibrate, v.calibration = r.calibration, v.nearness = r.nearness_power;
  v.silhouette = r.silhouette_tau_mm, v.per_part = r.silhouette_per_part, v.silhouette_params = r.silhouette;
  return v;
}

PoseCalibration LearnCalibration(const std::vector<StreamedSequence>& all, const PoseVariant& v) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, v, &pooled);
  PoseVariant plain = v;
  plain.fuse = false, plain.smooth = 1.0f, plain.smooth_ext = 0, plain.calibrate = false;
  const PoseRecipe recipe = RecipeOf(plain, {});
  // Per joint: sums for the centred fit t = s r + b (r, t root-relative, mm).
  std::array<Point3, kJointCount> sum_r{}, sum_t{};
  std::array<double, kJointCount> rr{}, rt{}, n{};
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      const Skeleton& t = f.frame->truth;
      if (!HasEveryJoint(t)) continue;
      const Skeleton out = RefinePose(f.top, f.near, nullptr, recipe, kK, &f.near_dist, EvidenceOf(f));
      for (size_t j = 0; j < kJointCount; ++j) {
        if (j == kRoot) continue;
        const Point3 a = Sub(out.joints[j].position, out.joints[kRoot].position);
        const Point3 b = Sub(t.joints[j].position, t.joints[kRoot].position);
        sum_r[j] = {sum_r[j].x + a.x, sum_r[j].y + a.y, sum_r[j].z + a.z};
        sum_t[j] = {sum_t[j].x + b.x, sum_t[j].y + b.y, sum_t[j].z + b.z};
        rr[j] += static_cast<double>(a.x) * a.x + static_cast<double>(a.y) * a.y + static_cast<double>(a.z) * a.z;
        rt[j] += static_cast<double>(a.x) * b.x + static_cast<double>(a.y) * b.y + static_cast<double>(a.z) * b.z;
        ++n[j];
      }
    }
  }
  PoseCalibration c;
  for (size_t j = 0; j < kJointCount; ++j) {
    if (j == kRoot || n[j] < 2) continue;
    const double m = n[j];
    const Point3 mr{static_cast<float>(sum_r[j].x / m), static_cast<float>(sum_r[j].y / m), static_cast<float>(sum_r[j].z / m)};
    const Point3 mt{static_cast<float>(sum_t[j].x / m), static_cast<float>(sum_t[j].y / m), static_cast<float>(sum_t[j].z / m)};
    const double var = rr[j] - m * (static_cast<double>(mr.x) * mr.x + static_cast<double>(mr.y) * mr.y + static_cast<double>(mr.z) * mr.z);
    const double cov = rt[j] - m * (static_cast<double>(mr.x) * mt.x + static_cast<double>(mr.y) * mt.y + static_cast<double>(mr.z) * mt.z);
    const float scale = var > 0 ? static_cast<float>(cov / var) : 1.0f;
    c.scale[j] = scale;
    c.offset[j] = {mt.x - scale * mr.x, mt.y - scale * mr.y, mt.z - scale * mr.z};
  }
  return c;
}

// The candidates' live skeletons of enrollment pooled and weighted as RefinePose pools
// their output skeletons (the variant's plain weighted mean: no robust average,
// widening or calibration, which belong to output skeletons).
Skeleton CandidatesLive(const StreamedFrame& f, const PoseVariant& v) {
  PoseRecipe mean = RecipeOf(v, {});
  mean.fuse = false, mean.calibrate = false, mean.keep_share = 1.0f, mean.widen_above_mm = 0;
  return RefinePose(f.top_live, f.near_live, nullptr, mean, kK, &f.near_dist, EvidenceOf(f));
}

Skeleton PoseOf(const StreamedFrame& f, const PoseVariant& v, const PoseRecipe& recipe) {
  const Skeleton* live = f.frame->has_morph ? &f.frame->morph : nullptr;
  if (!v.differential || !recipe.fuse || live == nullptr) return RefinePose(f.top, f.near, live, recipe, kK, &f.near_dist, EvidenceOf(f));
  PoseRecipe unfused = recipe;
  unfused.fuse = false;
  const Skeleton average = RefinePose(f.top, f.near, nullptr, unfused, kK, &f.near_dist, EvidenceOf(f));
  return FuseRootRelative(average, DifferentialLive(average, *live, CandidatesLive(f, v), kK), recipe.fusion, kK);
}

PoseTally ScoreVariant(const std::vector<StreamedSequence>& all, const PoseVariant& v, const JointFusion& fusion) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, v, &pooled);
  PoseTally tally;
  for (const StreamedSequence& s : streams) {
    PoseSmoother smoother(v.smooth, v.smooth_ext);
    const PoseRecipe recipe = RecipeOf(v, fusion);
    const bool smooth = v.smooth < 1.0f || (v.smooth_ext > 0 && v.smooth_ext < 1.0f);
    for (const StreamedFrame& f : s.frames) {
      Skeleton out = PoseOf(f, v, recipe);
      if (smooth) out = smoother.Push(out, kK);
      tally.Add(out, f.frame->truth);
    }
  }
  return tally;
}

namespace {

constexpr int kFusionSteps = 11;  // weights 0, 0.1, .., 1

float StepWeight(int w) { return static_cast<float>(w) / (kFusionSteps - 1); }

// One live joint as LearnFusion weighs it: the retrieved joint (root-relative; the
// root itself absolute), the live joint's difference from it, the truth, and the
// length of that difference (0 for the root, which is always fused).
struct FusionUse {
  Point3 base, d, want;
  float gap;
};

// Joint j of a frame as the fusion sees it: the retrieved skeleton r, the live one l
// (its bias removed) and the truth t, root-relative (the root itself absolute).
FusionUse UseOf(const Skeleton& r, const Skeleton& l, const Skeleton& t, size_t j, const Point3& bias) {
  auto placed = [j](const Skeleton& s) {
    return j == kRoot ? s.joints[j].position : Sub(s.joints[j].position, s.joints[kRoot].position);
  };
  const Point3 base = placed(r), want = placed(t);
  const Point3 d = Sub(j == kRoot ? placed(l) : Sub(placed(l), bias), base);
  return {base, d, want, j == kRoot ? 0.0f : std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z)};
}

double FusedError(const FusionUse& u, const AxisWeights& w) {
  return Dist({u.base.x + w.x * u.d.x, u.base.y + w.y * u.d.y, u.base.z + w.z * u.d.z}, u.want);
}

// The summed error of `uses` fused with w where their gap is within max_gap, unfused
// beyond it.
double GroupError(const std::vector<FusionUse>& uses, float max_gap, const AxisWeights& w) {
  double e = 0;
  for (const FusionUse& u : uses) e += u.gap <= max_gap ? FusedError(u, w) : Dist(u.base, u.want);
  return e;
}

// The grid weight, the same on every axis, with the lowest GroupError (ties: the
// lower); with per_axis, then each axis's own weight in turn (3 sweeps, a change only
// when it lowers the error). The error is left in *error.
AxisWeights BestWeights(const std::vector<FusionUse>& uses, float max_gap, bool per_axis, double* error) {
  AxisWeights best;
  *error = GroupError(uses, max_gap, best);
  for (int w = 1; w < kFusionSteps; ++w) {
    const double e = GroupError(uses, max_gap, AxisWeights::All(StepWeight(w)));
    if (e < *error) *error = e, best = AxisWeights::All(StepWeight(w));
  }
  if (!per_axis) return best;
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (float AxisWeights::*axis : {&AxisWeights::x, &AxisWeights::y, &AxisWeights::z}) {
      for (int w = 0; w < kFusionSteps; ++w) {
        AxisWeights trial = best;
        trial.*axis = StepWeight(w);
        const double e = GroupError(uses, max_gap, trial);
        if (e < *error) *error = e, best = trial;
      }
    }
  }
  return best;
}

// The live skeleton's mean root-relative offset from the truth per joint, over the
// frames that have it.
std::array<Point3, kJointCount> LiveBias(const std::vector<StreamedSequence>& streams) {
  std::array<Point3, kJointCount> bias{};
  std::array<double, kJointCount> count{};
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      if (!f.frame->has_morph || !HasEveryJoint(f.frame->truth)) continue;
      const Skeleton& l = f.frame->morph;
      const Skeleton& t = f.frame->truth;
      for (size_t j = 0; j < kJointCount; ++j) {
        if (j == kRoot || l.joints[j].confidence <= 0) continue;
        const Point3 d = Sub(Sub(l.joints[j].position, l.joints[kRoot].position),
                             Sub(t.joints[j].position, t.joints[kRoot].position));
        bias[j] = {bias[j].x + d.x, bias[j].y + d.y, bias[j].z + d.z};
        ++count[j];
      }
    }
  }
  for (size_t j = 0; j < kJointCount; ++j) {
    const float n = static_cast<float>(std::max(1.0, count[j]));
    bias[j] = {bias[j].x / n, bias[j].y / n, bias[j].z / n};
  }
  return bias;
}

}  // namespace

JointFusion LearnFusion(const std::vector<StreamedSequence>& all, const PoseVariant& variant, bool use_bias,
                        bool per_axis) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, variant, &pooled);
  PoseVariant plain = variant;
  plain.fuse = false, plain.smooth = 1.0f, plain.smooth_ext = 0;  // the calibration stays
  const PoseRecipe unfused = RecipeOf(plain, {});
  const std::array<Point3, kJointCount> bias = use_bias ? LiveBias(streams) : std::array<Point3, kJointCount>{};
  // uses[joint][class]; class 0 measured, 1 inferred.
  std::array<std::array<std::vector<FusionUse>, 2>, kJointCount> uses;
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      if (!f.frame->has_morph || !HasEveryJoint(f.frame->truth)) continue;
      const Skeleton r = RefinePose(f.top, f.near, nullptr, unfused, kK, &f.near_dist, EvidenceOf(f));
      const Skeleton l = variant.differential ? DifferentialLive(r, f.frame->morph, CandidatesLive(f, variant), kK)
                                              : f.frame->morph;
      const Skeleton& t = f.frame->truth;
      for (size_t j = 0; j < kJointCount; ++j) {
        const float conf = l.joints[j].confidence;
        if (conf > 0) uses[j][conf >= 1.0f ? 0 : 1].push_back(UseOf(r, l, t, j, bias[j]));
      }
    }
  }
  JointFusion best;
  double best_total = -1;
  for (float gap : {100.0f, 150.0f, 200.0f, 250.0f, 300.0f, 400.0f, 1e6f}) {
    JointFusion f;
    f.max_gap_mm = gap;
    f.live_bias = bias;
    double total = 0;
    for (size_t j = 0; j < kJointCount; ++j) {
      for (int cls = 0; cls < 2; ++cls) {
        double error = 0;
        (cls == 0 ? f.measured : f.inferred)[j] = BestWeights(uses[j][static_cast<size_t>(cls)], gap, per_axis, &error);
        if (j != kRoot) total += error;
      }
    }
    if (best_total < 0 || total < best_total) best_total = total, best = f;
  }
  return best;
}

JointFusion LearnFusionForP(const std::vector<StreamedSequence>& all, const PoseVariant& variant,
                            const JointFusion& start) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, variant, &pooled);
  constexpr int kSteps = kFusionSteps;
  constexpr double kThreshold = 150.0 * (kJointCount - 1);  // on a frame's sum of root-relative errors
  PoseVariant plain = variant;
  plain.fuse = false, plain.smooth = 1.0f, plain.smooth_ext = 0;
  const PoseRecipe unfused = RecipeOf(plain, {});
  // Per (joint, class): the frames where that weight acts, with the joint's error per
  // step (the same weight on every axis) and, last, at the start's own weights.
  constexpr size_t kStart = kSteps;
  struct Use {
    size_t frame;
    std::array<float, kSteps + 1> e;
  };
  std::array<std::array<std::vector<Use>, 2>, kJointCount> uses;
  std::vector<double> sum;  // per frame: the sum of its root-relative joint errors at `start`
  JointFusion f = start;
  auto weight_of = [&](size_t j, int cls) -> AxisWeights& { return cls == 0 ? f.measured[j] : f.inferred[j]; };
  // The grid step of weights the same on every axis and on the grid, else kStart.
  auto step_of = [&](const AxisWeights& w) {
    for (size_t step = 0; step < kSteps; ++step) {
      const float a = StepWeight(static_cast<int>(step));
      if (w.x == a && w.y == a && w.z == a) return step;
    }
    return kStart;
  };
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& fr : s.frames) {
      const Skeleton& t = fr.frame->truth;
      if (!HasEveryJoint(t)) continue;
      const Skeleton r = RefinePose(fr.top, fr.near, nullptr, unfused, kK, &fr.near_dist, EvidenceOf(fr));
      double frame_sum = 0;
      for (size_t j = 0; j < kJointCount; ++j) {
        if (j == kRoot) continue;
        const float conf = fr.frame->has_morph ? fr.frame->morph.joints[j].confidence : 0.0f;
        // Without a live joint, the live skeleton is the retrieved one: no difference.
        const FusionUse fused = conf > 0 ? UseOf(r, fr.frame->morph, t, j, f.live_bias[j]) : UseOf(r, r, t, j, {});
        if (conf <= 0 || fused.gap > f.max_gap_mm) {
          frame_sum += Dist(fused.base, fused.want);
          continue;
        }
        const int cls = conf >= 1.0f ? 0 : 1;
        Use u{sum.size(), {}};
        for (int w = 0; w < kSteps; ++w) {
          u.e[static_cast<size_t>(w)] = static_cast<float>(FusedError(fused, AxisWeights::All(StepWeight(w))));
        }
        u.e[kStart] = static_cast<float>(FusedError(fused, weight_of(j, cls)));
        frame_sum += u.e[kStart];
        uses[j][static_cast<size_t>(cls)].push_back(u);
      }
      sum.push_back(frame_sum);
    }
  }
  long right = 0;
  double total = 0;
  for (double x : sum) right += x <= kThreshold, total += x;
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool changed = false;
    for (size_t j = 0; j < kJointCount; ++j) {
      for (int cls = 0; cls < 2; ++cls) {
        const std::vector<Use>& u = uses[j][static_cast<size_t>(cls)];
        const size_t now = step_of(weight_of(j, cls));
        size_t best = now;
        long best_right = right;
        double best_total = total;
        for (size_t w = 0; w < kSteps; ++w) {
          if (w == now) continue;
          long r = right;
          double tot = total;
          for (const Use& x : u) {
            const double before = sum[x.frame], after = before - x.e[now] + x.e[w];
            r += (after <= kThreshold) - (before <= kThreshold);
            tot += after - before;
          }
          if (r > best_right || (r == best_right && tot < best_total)) best = w, best_right = r, best_total = tot;
        }
        if (best == now) continue;
        for (const Use& x : u) sum[x.frame] += x.e[best] - x.e[now];
        right = best_right, total = best_total, changed = true;
        weight_of(j, cls) = AxisWeights::All(StepWeight(static_cast<int>(best)));
      }
    }
    if (!changed) break;
  }
  return f;
}

std::string FusionText(const JointFusion& f) {
  char buf[48];
  auto weights = [&buf](const std::array<AxisWeights, kJointCount>& w) {
    std::string text = "{{";
    for (size_t j = 0; j < kJointCount; ++j) {
      std::snprintf(buf, sizeof buf, "%s{%.1ff, %.1ff, %.1ff}", j ? ", " : "", static_cast<double>(w[j].x),
                    static_cast<double>(w[j].y), static_cast<double>(w[j].z));
      text += buf;
    }
    return text + "}}";
  };
  std::string out = "max_gap_mm " + std::to_string(static_cast<int>(f.max_gap_mm)) + "; measured " +
                    weights(f.measured) + "; inferred " + weights(f.inferred);
  out += "; live_bias {";
  auto mm = [](float x) { return std::round(x) == 0.0f ? 0.0 : static_cast<double>(x); };  // never "-0"
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3& b = f.live_bias[j];
    std::snprintf(buf, sizeof buf, "%s{%.0ff, %.0ff, %.0ff}", j ? ", " : "", mm(b.x), mm(b.y), mm(b.z));
    out += buf;
  }
  return out + "}";
}

}  // namespace depthcap::app
