// Training the offset-voting forest: extremely randomised regression trees (random
// depth-comparison features and thresholds, the best of them per node) whose split
// objective is Girshick et al. 2011's reduction of the offset variance (the sum of
// squared deviations of the pixels' offsets to all joints, summed over joints), and
// whose leaves keep per joint the modes of the nearby offsets (mean shift).
//
// Deterministic: the same TrainingSet and options give the same Forest, bit for bit,
// for any thread count and on every machine (the project's own Rng; the integer
// features; double only for comparing split gains, which IEEE makes exact).
//
// Thread-safety: TrainingSet is built by one thread; TrainForest reads it from
// `threads` threads at once.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/forest/forest.h"
#include "lib/forest/patch.h"

namespace depthcap::forest {

inline constexpr size_t kOffsetDims = 3 * kJointCount;

struct TrainOptions {
  int trees = 5;
  int max_depth = 20;
  int features = 300;           // random candidate features per node
  int thresholds = 5;           // random thresholds per candidate (drawn from its values)
  int min_leaf = 20;            // a node with fewer than 2 * min_leaf pixels is a leaf
  int split_sample_cap = 1000;  // a larger node chooses its split on this many of its pixels
  int32_t max_offset = 200000;  // |probe offset| per axis, pixel * mm (~700 mm at f = 285)
  int modes = 2;                // at most this many votes per joint per leaf (1..kMaxModes)
  int vote_radius_mm = 300;     // only offsets this short make a leaf's votes
  // The leaf mean shift's windows, mm, after the start at the mean (0 ends the list).
  std::array<int32_t, 8> leaf_windows_mm{300, 200, 150, 120, 100, 100, 0, 0};
  uint64_t seed = 1;
  int threads = 1;  // trees trained at once; the result does not depend on it
};

// InvalidArgument naming the first option out of range.
Status CheckTrainOptions(const TrainOptions& o);

// The training pixels: per frame the person's patch and some random person pixels,
// each with its offsets (mm) from its 3D point to every true joint.
class TrainingSet {
 public:
  struct Sample {
    uint32_t patch = 0;
    uint16_t u = 0, v = 0;   // frame pixel
    uint16_t depth_mm = 0;   // its depth
    int32_t reciprocal = 0;  // DepthReciprocal of its depth

    ProbeOrigin origin() const { return {u, v, depth_mm, reciprocal}; }
  };

  // Adds up to `pixels` person pixels of `frame` (mask 1, depth > 0), chosen by a
  // generator seeded with `seed`; the offsets to `truth`'s joints are rounded to mm
  // and clamped to +-32767. Returns how many were added (0: no person pixel).
  // REQUIRES: the mask has the frame's size; truth has every joint.
  size_t AddFrame(const DepthFrame& frame, const Mask& mask, const Skeleton& truth, int pixels, uint64_t seed);

  size_t size() const { return samples_.size(); }
  size_t frames() const { return patches_.size(); }
  size_t bytes() const;  // memory held, approximately
  const Sample& sample(size_t i) const { return samples_[i]; }
  const int16_t* offsets(size_t i) const { return offsets_.data() + i * kOffsetDims; }
  const DepthPatch& patch(uint32_t i) const { return patches_[i]; }

 private:
  std::vector<DepthPatch> patches_;
  std::vector<Sample> samples_;
  std::vector<int16_t> offsets_;  // kOffsetDims per sample: joint j's x, y, z at 3j..3j+2
};

// A frame as a mirror shows it, for training on both sides of the body: the columns
// flipped (u -> width - 1 - u) in the depth and the mask, the principal point moved
// to width - 1 - cx so that each pixel's 3D point is the original's with X negated,
// and the truth's X negated with left and right swapped (the mirrored person's left
// hand is the original's right). Mirroring twice gives the original back.
struct MirroredFrame {
  DepthFrame frame;
  Mask mask;
  Skeleton truth;
};
// REQUIRES: the mask has the frame's size.
MirroredFrame MirrorFrame(const DepthFrame& frame, const Mask& mask, const Skeleton& truth);

// The joint a mirror shows in place of `j`: left and right swapped, the others kept.
Joint MirrorJoint(Joint j);

// Called with the pixels placed in leaves so far (all trees) and the total (trees *
// set size); from one thread at a time.
using TrainProgress = std::function<void(size_t done, size_t total)>;

// InvalidArgument for bad options or an empty set.
Result<Forest> TrainForest(const TrainingSet& set, const TrainOptions& options, const TrainProgress& progress = {});

}  // namespace depthcap::forest
