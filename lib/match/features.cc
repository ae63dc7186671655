#include "lib/match/features.h"

#include <algorithm>
#include <cmath>

#include "lib/segment/segment.h"

namespace depthcap {
namespace {

// x (about -1..1) as UQ1.15 around the middle of the range: 32768 + x * 16384 * weight.
uint16_t Centred(double x, double weight) {
  const double v = 32768.0 + x * 16384.0 * weight;
  return static_cast<uint16_t>(std::lround(std::clamp(v, 0.0, 65535.0)));
}

constexpr Joint kSkeletonTerms[] = {Joint::kLeftHand, Joint::kRightHand, Joint::kLeftElbow, Joint::kRightElbow};
constexpr Joint kBodyTerms[] = {Joint::kLeftKnee, Joint::kRightKnee, Joint::kLeftFoot, Joint::kRightFoot, Joint::kHead};

void AppendShape(const StoredPersonStats& s, double weight, std::vector<uint16_t>* out) {
  const double w_px = s.max_u - s.min_u + 1, h_px = s.max_v - s.min_v + 1;
  out->push_back(Centred(w_px / h_px - 0.5, weight));
  out->push_back(Centred(2.0 * (static_cast<double>(s.centroid_px.v) - s.min_v) / h_px - 1.0, weight));
}

// Each joint's offset from the torso, over the person's metric height, x y z.
template <size_t N>
void AppendSkeleton(const FrameObservation& f, const FeatureSpec& spec, const Joint (&joints)[N], double weight,
                    std::vector<uint16_t>* out) {
  const double h_px = f.stats.max_v - f.stats.min_v + 1;
  const double height_mm = std::max(1.0, h_px * f.stats.median_depth_mm / spec.fy);
  const Point3 torso = f.live ? (*f.live)[Joint::kTorso].position : Point3{};
  for (Joint j : joints) {
    const bool ok = f.live && (*f.live)[j].confidence > 0;
    const Point3 p = ok ? (*f.live)[j].position : torso;
    out->push_back(Centred(2.0 * (p.x - torso.x) / height_mm, weight));
    out->push_back(Centred(2.0 * (p.y - torso.y) / height_mm, weight));
    out->push_back(Centred(2.0 * (p.z - torso.z) / height_mm, weight));
  }
}

// The projection descriptors' values times weight (saturated), or zeros.
void AppendProjection(const std::vector<uint16_t>* values, double weight, std::vector<uint16_t>* out) {
  const bool ok = values != nullptr && values->size() == kProjectionValues;
  for (size_t i = 0; i < kProjectionValues; ++i) {
    const double v = ok ? (*values)[i] * weight : 0.0;
    out->push_back(static_cast<uint16_t>(std::lround(std::min(v, 65535.0))));
  }
}

}  // namespace

StoredPersonStats ToStoredStats(const PersonStats& s) {
  StoredPersonStats out;
  out.pixel_count = static_cast<uint32_t>(s.pixel_count);
  out.min_u = s.min_u;
  out.min_v = s.min_v;
  out.max_u = s.max_u;
  out.max_v = s.max_v;
  out.centroid_px = s.centroid_px;
  out.median_depth_mm = s.median_depth_mm;
  out.centroid_mm = s.centroid_mm;
  return out;
}

const char* FeatureSetName(FeatureSet f) {
  switch (f) {
    case FeatureSet::kPaper: return "paper (FD k>0, M=128, K=16)";
    case FeatureSet::kBothSigns: return "+ both frequency signs";
    case FeatureSet::kShape: return "+ bbox aspect, centroid height";
    case FeatureSet::kSkeleton: return "+ live hands/elbows rel. torso (depth)";
    case FeatureSet::kBody: return "+ live knees/feet/head rel. torso";
  }
  return "?";
}

FeatureSpec MatchingFeatureSpec() {
  FeatureSpec s;
  s.set = FeatureSet::kBody;
  s.weight = 4.0;
  s.body_weight = 0.25;
  s.projection_weight = kMatchingProjectionWeight;
  return s;
}

size_t FeatureDim(FeatureSet set, size_t coefficients) {
  size_t dim = coefficients;
  if (set >= FeatureSet::kShape) dim += 2;
  if (set >= FeatureSet::kSkeleton) dim += 3 * std::size(kSkeletonTerms);
  if (set >= FeatureSet::kBody) dim += 3 * std::size(kBodyTerms);
  return dim;
}

size_t FeatureDim(const FeatureSpec& spec, size_t coefficients) {
  return FeatureDim(spec.set, coefficients) + (spec.projection_weight > 0 ? kProjectionValues : 0);
}

std::vector<uint16_t> FrameFeatures(const FrameObservation& f, const FeatureSpec& spec) {
  std::vector<uint16_t> out = *f.descriptor;
  if (spec.set >= FeatureSet::kShape) AppendShape(f.stats, spec.weight, &out);
  if (spec.set >= FeatureSet::kSkeleton) AppendSkeleton(f, spec, kSkeletonTerms, spec.weight, &out);
  if (spec.set >= FeatureSet::kBody) AppendSkeleton(f, spec, kBodyTerms, spec.weight * spec.body_weight, &out);
  if (spec.projection_weight > 0) AppendProjection(f.projection, spec.projection_weight, &out);
  return out;
}

FeatureDatabase FeaturesOf(const MotionDatabase& db, const FeatureSpec& spec) {
  FeatureDatabase out;
  out.dim = FeatureDim(spec, static_cast<size_t>(db.params.coefficients));
  for (const Motion& m : db.motions) {
    std::vector<uint16_t> frames;
    for (const MotionFrame& f : m.frames) {
      const Skeleton* stored = f.has_live ? &f.live : spec.use_stored_skeleton ? &f.skeleton : nullptr;
      const std::vector<uint16_t>* projection = f.projection.empty() ? nullptr : &f.projection;
      const std::vector<uint16_t> v = FrameFeatures({&f.descriptor.values, f.stats, stored, projection}, spec);
      frames.insert(frames.end(), v.begin(), v.end());
    }
    out.AddMotion(frames, m.frames.size());
  }
  return out;
}

}  // namespace depthcap
