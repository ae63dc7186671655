// The matcher of `depthcap eval`: a database built in memory from train sequences
// (as enrollment builds one), and each query sequence streamed through the matcher
// once, the retargeted skeletons of its best-matching motions and nearest database
// frames kept per frame, for every pose variant to be scored from (variants.h).
//
// Evaluation only (floats, no fixed point). Thread-safety: pure functions.
#pragma once
#include <cstdint>
#include <vector>

#include "app/depthcap/eval/frames.h"
#include "lib/match/feature_database.h"
#include "lib/match/frame_index.h"
#include "lib/match/matcher.h"
#include "lib/pose/silhouette.h"

namespace depthcap::app {

// A database for matching: features, per-frame data, actions, the index.
struct MatchSetup {
  FeatureDatabase db;
  std::vector<const EvalFrame*> db_frames;  // per database frame
  std::vector<int> db_action;               // per motion
  FrameIndex index;
  FeatureSpec spec;
  bool db_live_skeleton = false;  // database features from the morphological skeleton (else stored)
  bool steady_height = false;     // retarget by each person's median height over the motion (else per frame)
  std::vector<float> db_height;   // per database frame: its motion's median height, mm
  // The nearest frames for the pose from features of their own (pose_spec), when
  // separate_pose; else from the matching features' index above.
  bool separate_pose = false;
  FeatureSpec pose_spec;
  FeatureDatabase pose_db;
  FrameIndex pose_index;
};

// Builds the database of `train` for `spec` (and, when pose_spec is given, the
// separate pose index).
void BuildSetup(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec, bool db_live_skeleton,
                MatchSetup* out, const FeatureSpec* pose_spec = nullptr);

// The feature vector of a live (query) frame.
std::vector<uint16_t> LiveFeatures(const EvalFrame& f, const FeatureSpec& spec);

struct StreamedFrame {
  const EvalFrame* frame = nullptr;
  std::vector<Skeleton> top;                     // retargeted skeletons of the best motions, by cost
  std::vector<uint64_t> cost;                    // their window costs
  std::vector<Skeleton> near;                    // retargeted skeletons of the nearest database frames, nearest first
  std::vector<uint64_t> near_dist;               // their squared feature distances
  std::vector<int> top_action, near_action;      // the action of each of top and near
  std::vector<Skeleton> top_live, near_live;     // their live skeletons of enrollment, retargeted
                                                 // the same way (confidences 0: none)
  std::vector<SilhouetteFit> top_fit, near_fit;  // per candidate of top and near (AddSilhouetteFits)
  uint32_t motion = 0;                           // the best motion
  int action = 0;                                // its action
  size_t index = 0;                              // the frame's index in its sequence
};
struct StreamedSequence {
  const EvalSequence* seq = nullptr;
  std::vector<StreamedFrame> frames;  // matched frames only
  int voted_action = 0;               // most frequent action of the per-frame best motion
};

// Streams `test` through a matcher over `setup` (index null: every motion), keeping
// the `keep` best motions' skeletons per frame.
StreamedSequence StreamSequence(const EvalSequence& test, const MatchSetup& setup, bool use_index,
                                const MatcherParams& mp, size_t keep, size_t keep_near);

// Every candidate's SilhouetteFit against its frame's view, once, so the variants
// weighing by the silhouette (with these params) do not compute them again.
void AddSilhouetteFits(std::vector<StreamedSequence>* streams, const SilhouetteParams& params);

// Causal pools within the voted action: per frame, the action the best motions of
// this frame and the window - 1 before it (in its sequence) vote for most (ties: the
// newest frame's when it is among them, else the lowest action number), and top /
// near cut to the candidates of that action (unchanged when none is of it; top
// unchanged when only near has some).
std::vector<StreamedSequence> PoolWithinAction(const std::vector<StreamedSequence>& streams, size_t window);

}  // namespace depthcap::app
