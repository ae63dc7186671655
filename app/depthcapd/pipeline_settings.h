// The [matching] settings as the pipeline's and the model's options: window,
// shortlist and max_cost for the matcher, features for the model, right_handed for
// SkeletonOptions; [camera] learn_room_frames for the learned empty room. The configuration reaches only the
// installation-facing fields of SegmenterOptions and SkeletonOptions; their `tuning` (lib/segment/segment_tuning.h,
// lib/skeleton/skeleton_tuning.h: constants measured on recordings) keeps its defaults.
#pragma once

#include "app/depthcapd/settings.h"
#include "lib/core/status.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/user_pipeline.h"

namespace depthcap::daemon {

// max_cost (RMS feature distance per frame, descriptor units) becomes the matcher's
// squared threshold: (max_cost * 32768)^2.
PipelineOptions PipelineOptionsFrom(const ServiceSettings& s);
// InvalidArgument for an unknown feature set name.
Result<ModelOptions> ModelOptionsFrom(const ServiceSettings& s);

}  // namespace depthcap::daemon
