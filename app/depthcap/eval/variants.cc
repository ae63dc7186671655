#include "app/depthcap/eval/variants.h"

#include <array>

#include "lib/io/msr_action3d.h"
#include "lib/pose/point_math.h"

namespace depthcap::app {
namespace {

constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);
constexpr size_t kWideTop = 8, kWideNear = 32;  // the widened pool (PoseVariant::widen)

using pose_math::Sub;

// The frame's silhouette for RefinePose: the fits computed beforehand
// (AddSilhouetteFits), else (RefinePose falls back) the view.
SilhouetteEvidence EvidenceOf(const StreamedFrame& f) { return {&f.frame->view, &f.top_fit, &f.near_fit}; }

// The recipe whose pool the variant averages for these candidates: its own, or the
// wide pool when its own candidates spread more than v.widen.
PoseRecipe PoolRecipe(const std::vector<Skeleton>& top, const std::vector<Skeleton>& near, const PoseVariant& v) {
  PoseRecipe r = RecipeOf(v, {});
  if (!v.widen) return r;
  std::vector<Skeleton> pool(top.begin(), top.begin() + static_cast<long>(std::min(r.top_motions, top.size())));
  pool.insert(pool.end(), near.begin(), near.begin() + static_cast<long>(std::min(r.nearest_frames, near.size())));
  if (PoseSpread(pool) > *v.widen) r.top_motions = kWideTop, r.nearest_frames = kWideNear;
  return r;
}

// Per candidate the recipe pools from `top` and `near`, its PartSilhouetteCosts beside
// the fit PoolCandidates would weigh it by (CandidateFits): the frame's fits computed
// beforehand are of its own candidates (f.top, f.near, even when `top` and `near` are
// their live skeletons) with the params AddSilhouetteFits was given (the ablation
// passes the same ones: PoseAblation), else they are of `top` and `near`, computed
// from the view. Empty without fits.
std::vector<PartCosts> CandidatePartCosts(const std::vector<Skeleton>& top, const std::vector<Skeleton>& near,
                                          const StreamedFrame& f, const PoseRecipe& r, const SilhouetteParams& params) {
  const size_t nt = std::min(r.top_motions, top.size()), nn = std::min(r.nearest_frames, near.size());
  const std::vector<SilhouetteFit> fits =
      CandidateFits(EvidenceOf(f), top, r.top_motions, near, r.nearest_frames, params, kEvalK);
  std::vector<PartCosts> costs;
  if (fits.size() != nt + nn) return costs;
  const bool before = f.top_fit.size() >= nt && f.near_fit.size() >= nn;  // as CandidateFits decides
  const std::vector<Skeleton>& of_top = before ? f.top : top;
  const std::vector<Skeleton>& of_near = before ? f.near : near;
  for (size_t i = 0; i < fits.size(); ++i) {
    const Skeleton& s = i < nt ? of_top[i] : of_near[i - nt];
    costs.push_back(PartSilhouetteCosts(s, fits[i], f.frame->view, kEvalK, params));
  }
  return costs;
}

// The variant's average of `top` and `near` (the frame's candidates, or their live
// skeletons of enrollment), weighted by the frame's distances and silhouette fits.
Skeleton Average(const std::vector<Skeleton>& top, const std::vector<Skeleton>& near, const StreamedFrame& f,
                 const PoseVariant& v) {
  PoseRecipe r = PoolRecipe(top, near, v);
  if (v.per_part) r.silhouette.reset();  // weighed per part below
  PoseCandidates c = PoolCandidates(top, near, r, kEvalK, &f.near_dist, EvidenceOf(f));
  if (v.per_part && v.silhouette && c.skeletons.size() > 1) {
    const std::vector<PartCosts> costs = CandidatePartCosts(top, near, f, r, v.silhouette_params);
    if (costs.size() == c.skeletons.size()) c.Weigh(PartSilhouetteWeights(costs, *v.silhouette));
  }
  Skeleton out = c.skeletons.size() > 1 && v.keep < 1.0f ? RobustAverageSkeletons(c.skeletons, v.keep, kEvalK)
                                                         : AverageCandidates(c, kEvalK);
  if (v.calibration && !c.skeletons.empty()) out = CalibrateRootRelative(out, *v.calibration, kEvalK);
  return out;
}

// The candidates' live skeletons of enrollment pooled and weighted as the variant
// pools their output skeletons (its plain weighted mean: no robust average, widening
// or calibration, which belong to output skeletons).
Skeleton CandidatesLive(const StreamedFrame& f, const PoseVariant& v) {
  PoseVariant mean = v;
  mean.keep = 1.0f, mean.widen.reset(), mean.calibration.reset();
  return Average(f.top_live, f.near_live, f, mean);
}

// The smoother of the variant's stream.
PoseSmoother SmootherOf(const PoseVariant& v) {
  const PoseRecipe r = RecipeOf(v, {});
  if (!v.smooth_ext) return PoseSmoother(r);
  std::array<float, kJointCount> alpha{};
  alpha.fill(v.smooth);
  for (Joint j : {Joint::kLeftHand, Joint::kRightHand, Joint::kLeftFoot, Joint::kRightFoot}) {
    alpha[static_cast<size_t>(j)] = *v.smooth_ext;
  }
  return PoseSmoother(alpha, r.smooth_reference_hz);
}

}  // namespace

bool PoseVariant::IsRecipe() const {
  return keep >= 1.0f && !widen && !smooth_ext && !calibration && !per_part && !differential;
}

PoseRecipe RecipeOf(const PoseVariant& v, const JointFusion& fusion) {
  PoseRecipe r;
  r.top_motions = v.top_k, r.nearest_frames = v.near_k, r.nearness_power = v.nearness;
  if (v.silhouette) r.silhouette = SilhouetteWeighting{*v.silhouette, v.silhouette_params};
  r.fuse = v.fuse, r.fusion = fusion, r.smooth_alpha = v.smooth;
  return r;
}

PoseVariant VariantOf(const PoseRecipe& r, const std::string& name) {
  PoseVariant v;
  v.name = name, v.top_k = r.top_motions, v.near_k = r.nearest_frames, v.nearness = r.nearness_power;
  if (r.silhouette) v.silhouette = r.silhouette->tau_mm, v.silhouette_params = r.silhouette->params;
  v.fuse = r.fuse, v.smooth = r.smooth_alpha;
  return v;
}

const std::vector<StreamedSequence>& StreamsOf(const std::vector<StreamedSequence>& all, const PoseVariant& v,
                                               std::vector<StreamedSequence>* pooled) {
  if (v.vote_window == 0) return all;
  *pooled = PoolWithinAction(all, v.vote_window);
  return *pooled;
}

Skeleton UnfusedPose(const StreamedFrame& f, const PoseVariant& v) { return Average(f.top, f.near, f, v); }

Skeleton FusionLive(const StreamedFrame& f, const PoseVariant& v, const Skeleton& unfused) {
  return v.differential ? DifferentialLive(unfused, f.frame->live, CandidatesLive(f, v), kEvalK) : f.frame->live;
}

Skeleton VariantPose(const StreamedFrame& f, const PoseVariant& v, const JointFusion& fusion) {
  const PoseRecipe recipe = RecipeOf(v, fusion);
  const Skeleton* live = f.frame->has_live ? &f.frame->live : nullptr;
  if (v.IsRecipe()) return RefinePose(f.top, f.near, live, recipe, kEvalK, &f.near_dist, EvidenceOf(f));
  const Skeleton average = UnfusedPose(f, v);
  if (!recipe.fuse || live == nullptr) return average;
  return FuseRootRelative(average, FusionLive(f, v, average), recipe.fusion, kEvalK);
}

PoseTally ScoreVariant(const std::vector<StreamedSequence>& all, const PoseVariant& v, const JointFusion& fusion) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, v, &pooled);
  PoseTally tally;
  for (const StreamedSequence& s : streams) {
    PoseSmoother smoother = SmootherOf(v);
    for (const StreamedFrame& f : s.frames) tally.Add(smoother.Push(VariantPose(f, v, fusion), kEvalK), f.frame->truth);
  }
  return tally;
}

PoseCalibration LearnCalibration(const std::vector<StreamedSequence>& all, const PoseVariant& v) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, v, &pooled);
  PoseVariant plain = v;
  plain.calibration.reset();
  // Per joint: sums for the centred fit t = s r + b (r, t root-relative, mm).
  std::array<Point3, kJointCount> sum_r{}, sum_t{};
  std::array<double, kJointCount> rr{}, rt{}, n{};
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      const Skeleton& t = f.frame->truth;
      if (!HasEveryJoint(t)) continue;
      const Skeleton out = UnfusedPose(f, plain);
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
    const Point3 mr{static_cast<float>(sum_r[j].x / m), static_cast<float>(sum_r[j].y / m),
                    static_cast<float>(sum_r[j].z / m)};
    const Point3 mt{static_cast<float>(sum_t[j].x / m), static_cast<float>(sum_t[j].y / m),
                    static_cast<float>(sum_t[j].z / m)};
    const double var = rr[j] - m * (static_cast<double>(mr.x) * mr.x + static_cast<double>(mr.y) * mr.y +
                                    static_cast<double>(mr.z) * mr.z);
    const double cov = rt[j] - m * (static_cast<double>(mr.x) * mt.x + static_cast<double>(mr.y) * mt.y +
                                    static_cast<double>(mr.z) * mt.z);
    const float scale = var > 0 ? static_cast<float>(cov / var) : 1.0f;
    c.scale[j] = scale;
    c.offset[j] = {mt.x - scale * mr.x, mt.y - scale * mr.y, mt.z - scale * mr.z};
  }
  return c;
}

}  // namespace depthcap::app
