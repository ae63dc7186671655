#include "lib/pipeline/feature_names.h"

#include <array>
#include <string>
#include <utility>

namespace depthcap {
namespace {

// The first name of each set is the one FeatureSetConfigName gives; the second
// spelling is what the config file documents (lib/config).
constexpr std::array<std::pair<std::string_view, FeatureSet>, 7> kNames{{
    {"paper", FeatureSet::kPaper},
    {"both", FeatureSet::kBothSigns},
    {"shape", FeatureSet::kShape},
    {"depth", FeatureSet::kSkeleton},
    {"body", FeatureSet::kBody},
    {"both_signs", FeatureSet::kBothSigns},
    {"skeleton", FeatureSet::kSkeleton},
}};

}  // namespace

Result<FeatureSet> ParseFeatureSet(std::string_view name) {
  for (const auto& [text, set] : kNames) {
    if (text == name) return set;
  }
  return Status::InvalidArgument("features: '" + std::string(name) +
                                 "' is none of paper, both (both_signs), shape, depth (skeleton), body");
}

std::string_view FeatureSetConfigName(FeatureSet set) {
  for (const auto& [text, s] : kNames) {
    if (s == set) return text;
  }
  return "?";
}

}  // namespace depthcap
