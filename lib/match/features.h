// Per-frame feature vectors: what the matcher compares, built the same way for live
// frames (the daemon, depthcap eval's queries) and for database frames.
//
// A vector is the frame's Fourier descriptor (UQ1.15, as stored) followed, per
// FeatureSet, by extra terms, each a uint16 centred on 32768:
//   kPaper, kBothSigns: the descriptor only (the caller passes the descriptor of
//                       the matching parameters: positive k, or both signs);
//   kShape:    + bounding-box aspect and centroid height within the box;
//   kSkeleton: + live hand and elbow offsets from the torso (x, y, z; mm over the
//                person's metric height) from the live morphological skeleton.
// `weight` scales the extra terms against the descriptor; fy is the focal length
// (pixels) of the frame the statistics come from.
//
// Thread-safety: pure functions.
#pragma once
#include <cstdint>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/match/feature_database.h"
#include "lib/store/motion.h"

namespace depthcap {

enum class FeatureSet { kPaper = 0, kBothSigns, kShape, kSkeleton };
inline constexpr int kFeatureSetCount = 4;
const char* FeatureSetName(FeatureSet f);

struct FeatureSpec {
  FeatureSet set = FeatureSet::kShape;
  double weight = 1.0;
  double fy = 285.0;  // pixels; Intrinsics::KinectV1(320, 240).fy
};

struct FrameObservation {
  const std::vector<uint16_t>* descriptor = nullptr;  // UQ1.15 values, never null
  StoredPersonStats stats;
  const Skeleton* live = nullptr;  // the live morphological skeleton, or null
};

// Values per frame for a descriptor of `coefficients` values.
size_t FeatureDim(FeatureSet set, size_t coefficients);

std::vector<uint16_t> FrameFeatures(const FrameObservation& f, const FeatureSpec& spec);

// Every frame of `db` through FrameFeatures (its stored descriptor and statistics;
// no live skeleton is stored, so kSkeleton terms of database frames are neutral).
FeatureDatabase FeaturesOf(const MotionDatabase& db, const FeatureSpec& spec);

}  // namespace depthcap
