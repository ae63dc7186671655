// The pose ablation of `depthcap eval`: every pose variant (variants.h) scored on the
// train subjects' leave-one-out streams and on the test queries, each step chosen on
// the train streams alone; the last chosen row is the recipe the daemon ships
// (LearnedPoseRecipe(), lib/pose/refine.h).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "app/depthcap/eval/variants.h"

namespace depthcap::app {

struct VariantRow {
  PoseVariant v;
  PoseTally train, test;
};

// True when `candidate` (train LOSO) is better in p and no worse in mean error than
// `incumbent`: the rule for the steps added for p (a higher p bought with a higher
// mean error, or a gain within a few frames, is not taken).
bool BetterForP(const PoseTally& candidate, const PoseTally& incumbent);

// Why weighting the candidates of `chosen`'s own pool (by nearness or by silhouette)
// cannot change its figures, so those rows are not run; none when it can. A robust
// mean weighs every candidate alike, a pool of one has nothing to weigh, and the
// nearness weights weigh only nearest frames.
enum class Weighting { kNearness, kSilhouette };
std::optional<std::string> WhyWeightsCannotDiffer(const PoseVariant& chosen, Weighting weighting);

struct PoseAblationResult {
  std::vector<VariantRow> rows;    // in the order they were tried
  size_t final_row = 0;            // the chosen pose
  JointFusion fusion;              // its fusion weights, learned on the train subjects
  std::vector<std::string> notes;  // rows left out, and why
};

// The pose variants of the ablation, each scored on `loso` (the train subjects'
// leave-one-out streams) and on `test` (the queries); pool, weights, fusion and
// smoothing chosen on the train streams only. `silhouette`: the parameters the
// streams' silhouette fits were computed with (AddSilhouetteFits).
PoseAblationResult PoseAblation(const std::vector<StreamedSequence>& loso, const std::vector<StreamedSequence>& test,
                                const SilhouetteParams& silhouette);

}  // namespace depthcap::app
