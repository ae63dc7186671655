// The joints' shifts (forest.h's JointShift): per joint, the mean of truth minus
// estimate over a training set's frames, so that what the estimator gets wrong the
// same way on every frame (the feet placed 30-40 mm high on the training frames
// themselves) is taken out. Learned on the frames the trees were grown on: what the
// trees saw, they place best, so the shifts are the smaller part of the offset a new
// person shows (docs/forest.md has both).
//
// Deterministic: integer sums over the frames in order, whatever the thread count.
//
// Thread-safety: pure function; reads the forest and the set from `threads` threads.
#pragma once

#include <array>
#include <cstddef>
#include <functional>

#include "lib/core/status.h"
#include "lib/forest/estimate.h"
#include "lib/forest/forest.h"
#include "lib/forest/train.h"

namespace depthcap::forest {

struct ShiftStats {
  size_t frames = 0;  // frames the estimator placed (the others add nothing)
  // Per joint, the mean distance to the truth before and after the shift, mm.
  std::array<double, kJointCount> error_before_mm{}, error_after_mm{};
};

// Called with the frames estimated so far and the total; from one thread at a time.
using ShiftProgress = std::function<void(size_t done, size_t total)>;

// `forest`'s shifts learned on `set`'s frames with `options` (its own shifts applied:
// the result is the old shift plus the mean remaining error, clamped to
// kMaxShiftMm). A joint placed on no frame keeps its shift. InvalidArgument for an
// empty set or threads < 1.
Result<std::array<JointShift, kJointCount>> LearnJointShift(const Forest& forest, const TrainingSet& set,
                                                            const EstimatorOptions& options, int threads,
                                                            ShiftStats* stats = nullptr,
                                                            const ShiftProgress& progress = {});

}  // namespace depthcap::forest
