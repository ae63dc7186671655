// The per-joint fusion weights of `depthcap eval`'s poses (JointFusion, lib/pose/
// refine.h), learned from streams of the train subjects: the weights the daemon's
// LearnedPoseRecipe() ships.
#pragma once
#include <string>
#include <vector>

#include "app/depthcap/eval/variants.h"

namespace depthcap::app {

// Per-joint fusion weights (grid 0, 0.1, .., 1 per joint and confidence class, the
// same on every axis; gap from a short list) minimising the root-relative error of the
// top-k average on `streams` (the train subjects' leave-one-out streams).
// use_bias: also learn (and subtract) the live joints' mean offset from the truth.
// per_axis: then each axis's weight on its own (coordinate descent on the same grid).
// base: the pose variant fused (its fuse and smoothing are ignored).
JointFusion LearnFusion(const std::vector<StreamedSequence>& streams, const PoseVariant& base, bool use_bias,
                        bool per_axis = false);

// The fusion weights of `start` (its gap and bias kept) re-chosen for p: one weight at
// a time (joint and confidence class, grid 0, 0.1, .., 1, the same on every axis; up
// to 4 sweeps), the one giving the most frames of `streams` whose root-relative mean
// error of the fused, unsmoothed pose is <= 150 mm (ties: the lower total error).
// Non-differential fusion.
JointFusion LearnFusionForP(const std::vector<StreamedSequence>& streams, const PoseVariant& base,
                            const JointFusion& start);

// The weights as text: LearnedPoseRecipe()'s fusion initializers (lib/pose/refine.cc) and a table row.
std::string FusionText(const JointFusion& f);

}  // namespace depthcap::app
