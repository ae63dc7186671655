#include "lib/pipeline/feature_names.h"

#include <array>
#include <string>
#include <utility>

namespace depthcap {
namespace {

constexpr std::array<std::pair<std::string_view, FeatureSet>, 4> kNames{{
    {"paper", FeatureSet::kPaper},
    {"both", FeatureSet::kBothSigns},
    {"shape", FeatureSet::kShape},
    {"depth", FeatureSet::kSkeleton},
}};

}  // namespace

Result<FeatureSet> ParseFeatureSet(std::string_view name) {
  for (const auto& [text, set] : kNames) {
    if (text == name) return set;
  }
  return Status::InvalidArgument("features: '" + std::string(name) + "' is none of paper, both, shape, depth");
}

std::string_view FeatureSetConfigName(FeatureSet set) {
  for (const auto& [text, s] : kNames) {
    if (s == set) return text;
  }
  return "?";
}

}  // namespace depthcap
