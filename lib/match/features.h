// Per-frame feature vectors: what the matcher compares, built the same way for live
// frames (the daemon, depthcap eval's queries) and for database frames.
//
// A vector is the frame's Fourier descriptor (UQ1.15, as stored) followed, per
// FeatureSet, by extra terms, each a uint16 centred on 32768:
//   kPaper, kBothSigns: the descriptor only (the caller passes the descriptor of
//                       the matching parameters: positive k, or both signs);
//   kShape:    + bounding-box aspect and centroid height within the box;
//   kSkeleton: + live hand and elbow offsets from the torso (x, y, z; mm over the
//                person's metric height) from the live morphological skeleton;
//   kBody:     + the same offsets of the knees, feet and head.
// Any set: + the side and top projection descriptors (lib/descriptor/projection.h,
// kProjectionDescriptor each) times projection_weight, when that is > 0 (zeros for a
// frame without them).
// `weight` scales the extra terms against the descriptor (body_weight scales the
// kBody terms on top of it); fy is the focal length (pixels) of the frame the
// statistics come from. A joint with confidence 0 (not found) gives neutral terms.
//
// Database frames: FeaturesOf() takes the skeleton terms from the live
// morphological skeleton stored at enrollment (MotionFrame::live, schema 3), like a
// live frame's; frames without one (databases enrolled before schema 3) from their
// stored output skeleton (use_stored_skeleton, the default; ground truth for MSR
// Action3D, which matches worse: 46% instead of 71% action accuracy) or neutral.
// The projection terms come from the projection stored at enrollment
// (MotionFrame::projection, schema 4); frames without one (databases enrolled before
// schema 4) get zeros there: re-enroll them.
//
// Thread-safety: pure functions.
#pragma once
#include <cstdint>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/descriptor/projection.h"
#include "lib/match/feature_database.h"
#include "lib/store/motion.h"

namespace depthcap {

enum class FeatureSet { kPaper = 0, kBothSigns, kShape, kSkeleton, kBody };
inline constexpr int kFeatureSetCount = 5;
const char* FeatureSetName(FeatureSet f);

// kProjectionDescriptor, kProjectionValues: lib/descriptor/projection.h.

struct FeatureSpec {
  FeatureSet set = FeatureSet::kShape;
  double weight = 1.0;
  double fy = 285.0;                // pixels; Intrinsics::KinectV1(320, 240).fy
  double body_weight = 1.0;         // kBody terms (knees, feet, head), times `weight`
  bool use_stored_skeleton = true;  // FeaturesOf: skeleton terms from the stored skeleton
  double projection_weight = 0;     // side/top projection terms; 0 = none
};

struct FrameObservation {
  const std::vector<uint16_t>* descriptor = nullptr;  // UQ1.15 values, never null
  StoredPersonStats stats;                            // a live frame's: ToStoredStats(its Segmentation's stats)
  const Skeleton* live = nullptr;                     // the live morphological skeleton, or null
  const std::vector<uint16_t>* projection = nullptr;  // kProjectionValues values, or null
};

// lib/segment's person statistics in the stored form (lib/store/motion.h), field by
// field: a live frame's observation holds them as enrollment stored the database's.
struct PersonStats;
StoredPersonStats ToStoredStats(const PersonStats& s);

// The projection terms' weight of the matcher's default features (one constant: the
// daemon's "body" set and depthcap eval's default --projection-weight).
inline constexpr double kMatchingProjectionWeight = 2.0;

// The features the matcher uses by default, chosen on MSR Action3D's train subjects
// (leave one subject out; depthcap eval): kBody, weight 4, body_weight 0.25 (0.5
// before the live skeleton found hands in front of the body), plus the projection
// terms at kMatchingProjectionWeight.
FeatureSpec MatchingFeatureSpec();

// Values per frame for a descriptor of `coefficients` values.
size_t FeatureDim(FeatureSet set, size_t coefficients);
size_t FeatureDim(const FeatureSpec& spec, size_t coefficients);

std::vector<uint16_t> FrameFeatures(const FrameObservation& f, const FeatureSpec& spec);

// Every frame of `db` through FrameFeatures: its stored descriptor and statistics,
// its live skeleton (else its stored skeleton when spec.use_stored_skeleton, else
// none: neutral skeleton terms) and its stored projection (MotionFrame::projection,
// schema 4; none: zero projection terms).
FeatureDatabase FeaturesOf(const MotionDatabase& db, const FeatureSpec& spec);

}  // namespace depthcap
