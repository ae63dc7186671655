// `depthcap eval` as a whole: every experiment (experiments.h, ablation.h) on loaded
// sequences, the choices made on the train subjects alone, and the figures of every
// table the report prints (report.h). docs/accuracy.md explains the tables.
//
// Joint errors in mm, root = torso; frames without a segmented person are not scored
// (their share is reported), nor frames whose truth lacks joints (tally.h).
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/ablation.h"
#include "app/depthcap/eval/experiments.h"

namespace depthcap::app {

// The chosen pose of one test subject and its diagnostics.
struct SubjectRow {
  int subject = 0;
  PoseTally chosen;  // the chosen pose
  PoseTally alone;   // the live skeleton alone
  Floor floor;       // the retrieval floor, every 4th frame
  PoseTally either;  // the truth's knees and feet read either way round
};

// One whole-sequence action rule: its name and accuracy, %.
struct ActionRuleRow {
  std::string name;
  double train_loso = 0, test = 0;
};

struct EvalResults {
  EvalOptions options;
  size_t train_sequences = 0, test_sequences = 0;
  // Frames read, with a segmented person, and of those without a truth; all and test.
  size_t frames_read = 0, frames_kept = 0, lost = 0, test_read = 0, test_kept = 0, test_lost = 0;
  std::vector<FeatureRun> runs;      // the feature ablation; the last is the chosen features'
  std::vector<PoseTally> runs_pose;  // per run: the retrieval pose (the ablation's first row)
  PoseAblationResult pose;
  std::vector<SubjectRow> subjects;
  PoseTally either_all;  // the chosen pose, the legs either way round, all subjects
  std::vector<ActionRuleRow> rules;
  size_t rule = 0;       // the chosen rule (best train LOSO accuracy)
  PoseTally shipped;     // the daemon's recipe for this live skeleton on the chosen features' streams
  PoseTally plain_dtw;   // the chosen pose over plain DTW (not with quick)
  PoseTally live;        // the live skeleton alone
  long live_failed = 0;  // test frames where it failed
  // The streaming matcher: frames compared with plain DTW, same best motion, same action.
  long stream_frames = 0, stream_same = 0, stream_same_action = 0;
  std::vector<ShortlistRow> shortlists;  // not with quick

  const FeatureRun& main() const { return runs.back(); }
  const VariantRow& chosen() const { return pose.rows[pose.final_row]; }
  double action_accuracy() const { return rules[rule].test; }
};

// Runs every experiment of `options` on `sequences` (train and test by subject).
EvalResults Evaluate(const EvalOptions& options, const std::vector<EvalSequence>& sequences);

}  // namespace depthcap::app
