#include "app/depthcap/eval_features.h"

#include <algorithm>
#include <cmath>

namespace depthcap::app {
namespace {

// x (about -1..1) as UQ1.15 around the middle of the range: 32768 + x * 16384 * weight.
uint16_t Centred(double x, double weight) {
  const double v = 32768.0 + x * 16384.0 * weight;
  return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 65535.0)));
}

}  // namespace

const char* FeatureSetName(FeatureSet f) {
  switch (f) {
    case FeatureSet::kPaper: return "paper (FD k>0, M=128, K=16)";
    case FeatureSet::kBothSigns: return "+ both frequency signs";
    case FeatureSet::kShape: return "+ bbox aspect, centroid height";
    case FeatureSet::kSkeleton: return "+ live hands/elbows rel. torso (depth)";
  }
  return "?";
}

std::vector<uint16_t> FrameFeatures(const EvalFrame& f, FeatureSet set, double weight, double fy) {
  if (set == FeatureSet::kPaper) return f.fd_paper;
  std::vector<uint16_t> out = f.fd_both;
  if (set == FeatureSet::kBothSigns) return out;
  const double w_px = f.stats.max_u - f.stats.min_u + 1, h_px = f.stats.max_v - f.stats.min_v + 1;
  out.push_back(Centred(w_px / h_px - 0.5, weight));
  out.push_back(Centred(2.0 * (static_cast<double>(f.stats.centroid_px.v) - f.stats.min_v) / h_px - 1.0, weight));
  if (set == FeatureSet::kShape) return out;
  const double height_mm = std::max(1.0, h_px * f.stats.median_depth_mm / fy);
  const Point3 torso = f.has_morph ? f.morph[Joint::kTorso].position : Point3{};
  for (Joint j : {Joint::kLeftHand, Joint::kRightHand, Joint::kLeftElbow, Joint::kRightElbow}) {
    const JointState& s = f.morph[j];
    const bool ok = f.has_morph && s.confidence > 0;
    out.push_back(Centred(ok ? 2.0 * (s.position.x - torso.x) / height_mm : 0.0, weight));
    out.push_back(Centred(ok ? 2.0 * (s.position.y - torso.y) / height_mm : 0.0, weight));
    out.push_back(Centred(ok ? 2.0 * (s.position.z - torso.z) / height_mm : 0.0, weight));
  }
  return out;
}

}  // namespace depthcap::app
