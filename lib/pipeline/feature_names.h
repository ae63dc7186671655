// The feature set names a technician writes in the config ("paper", "both", "shape",
// "depth") and the FeatureSet (lib/match/features.h) each stands for.
// Thread-safety: pure functions.
#pragma once

#include <string_view>

#include "lib/core/status.h"
#include "lib/match/features.h"

namespace depthcap {

// "paper" -> kPaper, "both" or "both_signs" -> kBothSigns, "shape" -> kShape,
// "depth" or "skeleton" -> kSkeleton, "body" -> kBody; InvalidArgument naming the
// accepted names otherwise.
Result<FeatureSet> ParseFeatureSet(std::string_view name);

// The inverse: the config name of `set`.
std::string_view FeatureSetConfigName(FeatureSet set);

}  // namespace depthcap
