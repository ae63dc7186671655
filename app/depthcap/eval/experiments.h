// The experiments of `depthcap eval` on loaded sequences (frames.h): each feature set
// streamed against the train subjects' database, the train subjects left out one at
// a time (for every choice), whole-sequence recognition with the shortlists, and the
// diagnostics of the per-subject table (the retrieval floor, the truth's legs read
// either way round).
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/actions.h"
#include "app/depthcap/eval/options.h"
#include "app/depthcap/eval/variants.h"

namespace depthcap::app {

// One feature set of the ablation: actions by whole-sequence DTW and streaming
// votes, and the streamed frames of every query (for the pose variants).
struct FeatureRun {
  std::string name;
  ActionResult actions;
  std::vector<StreamedSequence> streams;
};

// The feature set `spec`: the train sequences' database, every test sequence
// streamed through it, and whole-sequence recognition (`full`: the exhaustive 1-NN too).
FeatureRun RunFeatures(const FeatureSpec& spec, const EvalConfig& cfg, const std::vector<const EvalSequence*>& train,
                       const std::vector<const EvalSequence*>& test, bool full);

// The neighbours per frame tried for whole-sequence recognition (chosen on train LOSO).
inline constexpr size_t kActionNeighbours[] = {8, 32, 64};

// Leave one train subject out: each train subject's sequences streamed against the
// other train subjects' database (for choosing pose variants and learning fusion
// weights on train data only); *actions gets whole-sequence recognition per
// kActionNeighbours value, summed over the held-out subjects.
std::vector<StreamedSequence> LeaveOneSubjectOut(const std::vector<const EvalSequence*>& train, const EvalConfig& cfg,
                                                 std::vector<ActionResult>* actions);

// The retrieval floor: per query frame (every `step`-th), the root-relative mean joint
// error of the database frame whose output skeleton, scaled as Retarget scales it,
// is nearest the truth; the mean over those frames and their share within 150 mm.
struct Floor {
  double mean_mm = 0, p = 0;
};
Floor RetrievalFloor(const MatchSetup& setup, const std::vector<const EvalSequence*>& queries, size_t step);

// `streams` scored with each frame's truth read either way round for the knees and
// feet (whichever is nearer the output), given `as_is`, their ScoreVariant with the
// truth as it is: a diagnostic of that defect, never a headline.
PoseTally ScoreLegsEitherWay(const std::vector<StreamedSequence>& streams, const PoseVariant& v,
                             const JointFusion& fusion, const PoseTally& as_is);

struct ShortlistRow {
  std::string name;
  ShortlistParams sp;
  ActionResult r;
  size_t exact_k = 7;  // bound-ordered searches (sp.max_motions 0): stop at the k-th best
};

// Whole-sequence recognition of `test` by every shortlist of the table, against the
// exhaustive 1-NN (computed and timed once).
std::vector<ShortlistRow> ShortlistAblation(const std::vector<const EvalSequence*>& train,
                                            const std::vector<const EvalSequence*>& test, const EvalConfig& cfg);

}  // namespace depthcap::app
