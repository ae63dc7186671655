// MatchingModel: a loaded motion database with everything the live pipeline derives
// from it once: the per-frame feature vectors (FeaturesOf, the same features the live
// frames get) and the FLANN frame index over them.
//
// Immutable once built and handed out as shared_ptr<const MatchingModel>: a reload
// builds a new model off the frame path and swaps the pointer between two frames;
// frames in flight keep the old one alive. An empty database gives a model that never
// matches (its joint model, when it has one, still makes the live skeleton).
//
// Thread-safety: every accessor is const and safe from any thread, except that
// FrameIndex::Knn keeps search state (frame_index.h): only one thread at a time may
// match against a model (the daemon's pipeline thread).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lib/match/feature_database.h"
#include "lib/match/features.h"
#include "lib/match/frame_index.h"
#include "lib/store/motion.h"

namespace depthcap {

struct ModelOptions {
  FeatureSpec features;    // which feature set; fy = the database frames' focal length
  FrameIndexParams index;  // the FLANN forest (seeded: the same trees every run)
};

class MatchingModel {
 public:
  // Takes the database; builds its features and index (cost: one pass over its
  // frames plus the index build, about 0.3 s of CPU and 1.7 G instructions for 10^5
  // frames of 77 feature values: docs/daemon.md, "The database load").
  static std::shared_ptr<const MatchingModel> Build(MotionDatabase database, const ModelOptions& options);

  const MotionDatabase& database() const { return database_; }
  const FeatureDatabase& features() const { return features_; }
  const FrameIndex& index() const { return index_; }
  const ModelOptions& options() const { return options_; }
  const std::string& identity() const { return database_.identity; }
  // The database's learned joint estimator (lib/forest), or null: the live skeleton is
  // then the morphological one (the database's live skeletons were made the same way).
  const forest::Forest* joint_model() const { return database_.joint_model.forest.get(); }
  int joint_inference() const { return database_.joint_model.inference; }  // the one its live skeletons were made by
  bool empty() const { return features_.frame_count() == 0; }
  // The live skeleton's median offset from the stored skeletons over the database's
  // frames that hold both (LiveOffsets::Median, lib/pose/refine.h). Where it says
  // the live skeleton defines its joints otherwise (DefinesJointsOtherwise: a joint
  // model trained on other skeletons than the enrolled ones), UserPipeline's recipe
  // fuses with it as its live_bias, so the pose keeps the database's definition;
  // else with none (DatabaseLiveBias). live_bias_frames() 0: no frame had both.
  const std::array<Point3, kJointCount>& live_bias() const { return live_bias_; }
  size_t live_bias_frames() const { return live_bias_frames_; }

  // Frame `frame` of motion `motion` (indices of the FeatureDatabase = of the
  // database). REQUIRES: both in range.
  const MotionFrame& frame(uint32_t motion, uint32_t frame) const;
  const Motion& motion(uint32_t motion) const;

 private:
  MatchingModel() = default;
  MotionDatabase database_;
  ModelOptions options_;
  FeatureDatabase features_;
  FrameIndex index_;
  std::array<Point3, kJointCount> live_bias_{};
  size_t live_bias_frames_ = 0;
};

}  // namespace depthcap
