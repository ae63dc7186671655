#include "app/depthcap/eval/ablation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>

#include "app/depthcap/eval/fusion.h"

namespace depthcap::app {

bool BetterForP(const PoseTally& candidate, const PoseTally& incumbent) {
  return candidate.p() > incumbent.p() && candidate.mpjpe_root() <= incumbent.mpjpe_root();
}

std::optional<std::string> WhyWeightsCannotDiffer(const PoseVariant& chosen, Weighting weighting) {
  if (chosen.keep < 1.0f) {
    return std::string(
        "the chosen mean is the robust one, which weighs every candidate alike, so each would repeat "
        "its figures.");
  }
  if (chosen.top_k + chosen.near_k < 2) {
    return std::string("the chosen pose is one candidate, which no weight changes, so each would repeat its figures.");
  }
  if (weighting == Weighting::kNearness && chosen.near_k == 0) {
    return std::string("the chosen mean has no nearest frames to weigh, so each would repeat its figures.");
  }
  return std::nullopt;
}

namespace {

// The robust per-joint average (RobustAverageSkeletons, untaken.h) of the mean `plain` (its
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
  std::vector<std::pair<size_t, size_t>> pools;  // a pool of one has nothing to trim
  if (plain.near_k + plain.top_k > 1) pools.push_back({plain.near_k, plain.top_k});
  for (std::pair<size_t, size_t> p : {std::pair<size_t, size_t>{16, 8}, {32, 8}}) {
    if (pools.empty() || p != pools[0]) pools.push_back(p);
  }
  for (const auto& [near, top] : pools) {
    for (float keep : {0.75f, 0.5f, 0.25f}) {
      char name[160];
      std::snprintf(name, sizeof name,
                    "robust mean of the %zu nearest frames and the top-%zu motions' frames, "
                    "per joint the %.0f%% nearest the median",
                    near, top, static_cast<double>(100 * keep));
      PoseVariant v = plain;
      v.name = name, v.near_k = near, v.top_k = top, v.keep = keep;
      add(v);
      if (BetterForP(rows->back().train, best_tally)) best_tally = rows->back().train, best = v;
    }
  }
  return best;
}

// Unsure frames averaged wider (PoseVariant::widen; wide pool: the top-8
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
      pool.insert(pool.end(), f.near.begin(),
                  f.near.begin() + static_cast<long>(std::min(plain.near_k, f.near.size())));
      spread.push_back(PoseSpread(pool));
    }
  }
  PoseVariant best = plain;
  if (spread.empty()) return best;
  std::sort(spread.begin(), spread.end());
  PoseTally best_tally = rows->back().train;
  for (const VariantRow& r : *rows) {
    if (r.v.top_k == plain.top_k && r.v.near_k == plain.near_k && r.v.keep == plain.keep && !r.v.widen) {
      best_tally = r.train;
    }
  }
  for (double q : {0.5, 0.7, 0.85, 0.95}) {
    PoseVariant v = plain;
    v.widen = std::round(spread[static_cast<size_t>(q * static_cast<double>(spread.size() - 1))]);
    const double widen = static_cast<double>(*v.widen);
    char name[192];
    std::snprintf(name, sizeof name,
                  "the same, but frames whose candidates spread more than %.0f mm (train "
                  "percentile %.0f) average the top-8 motions and 32 nearest frames",
                  widen, 100 * q);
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
  v.name = "+ per-joint scale and offset of the average (least squares; train figures cross-fitted by subject)";
  const PoseTally train =
      CrossFitted(loso, [&](const std::vector<StreamedSequence>& fit, const std::vector<StreamedSequence>& held) {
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
        r.v.calibration.has_value() == plain.calibration.has_value() && r.v.nearness == 0 && !r.v.fuse) {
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
PoseVariant SilhouetteRows(const PoseVariant& plain, const SilhouetteParams& params, std::vector<VariantRow>* rows,
                           Add add) {
  PoseVariant best = plain;
  PoseTally best_tally;
  for (const VariantRow& r : *rows) {
    if (r.v.name == plain.name) best_tally = r.train;
  }
  const std::pair<size_t, size_t> pools[] = {{plain.top_k, plain.near_k}, {8, 16}, {8, 32}};
  for (size_t i = 0; i < std::size(pools); ++i) {
    const auto [top, near] = pools[i];
    if (i > 0 && pools[i] == pools[0]) continue;  // a wider pool that is the chosen one
    if (i == 0 && top + near < 2) continue;       // one candidate: no weights to differ
    for (bool per_part : {false, true}) {
      for (float tau : {10.0f, 25.0f, 50.0f}) {
        char name[200];
        std::snprintf(
            name, sizeof name, "the chosen mean%s, candidates weighted by silhouette agreement%s, exp(-cost / %.0f mm)",
            i == 0
                ? ""
                : (" over the top-" + std::to_string(top) + " motions and " + std::to_string(near) + " nearest frames")
                      .c_str(),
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
PoseTally CrossFittedFusion(const std::vector<StreamedSequence>& loso, const PoseVariant& v,
                            const FusionLearner& learn) {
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

}  // namespace

PoseAblationResult PoseAblation(const std::vector<StreamedSequence>& loso, const std::vector<StreamedSequence>& test,
                                const SilhouetteParams& silhouette) {
  PoseAblationResult result;
  std::vector<VariantRow>& rows = result.rows;
  JointFusion* fusion = &result.fusion;
  size_t* final_row = &result.final_row;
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
  if (const std::optional<std::string> why = WhyWeightsCannotDiffer(chosen, Weighting::kNearness)) {
    result.notes.push_back("The nearness weighting rows are not run: " + *why);
  } else {
    chosen = NearnessRows(chosen, &rows, add);
  }
  if (const std::optional<std::string> why = WhyWeightsCannotDiffer(chosen, Weighting::kSilhouette)) {
    result.notes.push_back("The silhouette weighting rows of the chosen pool are not run: " + *why);
  }
  if (chosen.keep >= 1.0f) chosen = SilhouetteRows(chosen, silhouette, &rows, add);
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
  if (biased < best)
    best = biased, *final_row = rows.size() - 1;
  else
    *fusion = plain;
  // The live skeleton as a difference from the candidates' own live skeletons of
  // enrollment (DifferentialLive), its weights learned the same way (no bias: the
  // difference already cancels it).
  PoseVariant diff = chosen;
  diff.name =
      "+ fusion with the live skeleton's difference from the candidates' enrollment skeletons instead (learned)";
  diff.differential = true;
  const JointFusion kept = *fusion;
  *fusion = LearnFusion(loso, diff, false);
  const double differential = add(diff);
  if (differential < best)
    best = differential, *final_row = rows.size() - 1, chosen = diff;
  else
    *fusion = kept;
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
  return result;
}

}  // namespace depthcap::app
