// What `depthcap eval` runs: the split, the matcher and its features, the pose's
// silhouette parameters, and how much of the ablation (the CLI's flags, cmd_eval.cc).
#pragma once
#include <cstddef>
#include <optional>
#include <set>
#include <string>

#include "lib/match/features.h"
#include "lib/match/matcher.h"
#include "lib/match/shortlist.h"
#include "lib/pose/silhouette.h"

namespace depthcap::app {

struct EvalConfig {
  FeatureSpec spec = MatchingFeatureSpec();
  bool db_live_skeleton = true;  // database features from the live skeleton of enrollment (else the stored one)
  MatcherParams mp;
  ShortlistParams action_sp;   // whole-sequence recognition; max_motions 0: bound-ordered exact search
  size_t keep = 16;            // top motions kept per streamed frame
  size_t keep_near = 32;       // nearest frames kept per streamed frame
  bool steady_height = false;  // retarget by each person's median height over the motion (else per frame)
  // The nearest frames for the pose by features of their own (a second index); none:
  // by the matching features.
  std::optional<FeatureSpec> pose_spec;
  SilhouetteParams silhouette;  // the pose's silhouette weights
  const FeatureSpec* pose() const { return pose_spec ? &*pose_spec : nullptr; }
};

struct EvalOptions {
  std::set<int> train_subjects{1, 3, 5, 7};  // the database (and every choice)
  std::set<int> test_subjects{2, 4, 6, 8};   // the queries
  EvalConfig config;
  // Only the chosen features' row, no plain-DTW baseline, no shortlist table.
  bool quick = false;
  // Which skeleton EvalFrame::live is, for the report: "morphological" or "joint model
  // <hash prefix>" (load.h: the --joint-model file).
  std::string live_skeleton = "morphological";
  // For the report: "" when every frame's live skeleton is `live_skeleton`'s; else the
  // file pattern of the models the train subjects' frames got theirs from, each
  // trained without its subject (load.h: LoadCrossFitted).
  std::string cross_fit;
};

// The eval's defaults for the matcher (chosen on the train subjects; docs/accuracy.md):
// window 8, a shortlist of 16 motions from 64 neighbours ranked by nearest bound, and
// the same shortlist for whole-sequence recognition.
EvalConfig DefaultEvalConfig();

}  // namespace depthcap::app
