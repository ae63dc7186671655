// The motion database in memory: what the daemon matches against. Loaded whole from
// SQLite by LoadMotionDatabase() (load.h); written by the functions of write.h.
//
// Units: skeletons in mm (lib/core/skeleton.h), descriptors UQ1.15 (descriptor.h),
// person statistics as lib/segment's PersonStats (pixels, mm).
// Thread-safety: plain values; a loaded MotionDatabase is immutable by convention and
// may be read from any number of threads.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/descriptor/descriptor.h"
#include "lib/forest/estimate.h"
#include "lib/forest/forest.h"
#include "lib/store/sha256.h"

namespace depthcap {

// The person statistics stored with each frame (the fields of lib/segment's
// PersonStats, kept here so lib/store does not depend on segmentation).
struct StoredPersonStats {
  uint32_t pixel_count = 0;
  int32_t min_u = 0, min_v = 0, max_u = 0, max_v = 0;  // bounding box, inclusive, px
  Point2 centroid_px;                                  // px
  uint16_t median_depth_mm = 0;                        // mm
  Point3 centroid_mm;                                  // mm
};

struct MotionFrame {
  uint32_t frame_index = 0;  // frame number in the source recording (gaps: no person)
  Descriptor descriptor;     // params.coefficients values
  Skeleton skeleton;         // mm, with confidences
  StoredPersonStats stats;
  // The live morphological skeleton of the frame at enrollment (schema 3), what the
  // matcher's skeleton features of a database frame are built from (lib/match/
  // features.h) so that they compare like with like with a live frame's; has_live =
  // false (files enrolled before schema 3): none stored.
  Skeleton live;
  bool has_live = false;
  // The side and top projection descriptors of the frame at enrollment (schema 4):
  // kProjectionValues UQ1.15 values, side then top, DescribeProjections() with
  // ProjectionParams{} and kProjectionDescriptor (lib/descriptor/projection.h), what
  // the matcher's projection terms are built from (lib/match/features.h). Empty = none
  // (files enrolled before schema 4, or a frame whose projection failed); any other
  // length is refused by the writer and is Corruption in a file.
  std::vector<uint16_t> projection;
};

struct Motion {
  std::string uuid;    // "xxxxxxxx-xxxx-4xxx-yxxx-xxxxxxxxxxxx", lower case
  std::string name;    // "a01_s01_e01"
  std::string action;  // action label, "high arm wave"
  std::string source;  // where it came from ("msr-action3d/a01_s01_e01")
  double fps = 0;
  int64_t revision = 1;      // the larger revision wins a merge
  std::string created_at;    // ISO 8601 UTC, "2026-01-31T12:00:00Z"
  std::string content_hash;  // ContentHash(frames), 64 hex digits
  std::vector<MotionFrame> frames;
};

// The learned joint estimator stored with a database (schema 5, lib/forest). When a
// database has one, every frame's live skeleton (MotionFrame::live) was made by it at
// enrollment and the daemon's live skeleton is its estimate too, so the matcher
// compares like with like; without one, both are the morphological skeleton. An
// older release's database keeps the inference its live skeletons were made by, and
// the daemon and enrollment run that one on it (forest::InferenceOptions).
struct StoredJointModel {
  std::shared_ptr<const forest::Forest> forest;  // null: the database has none
  std::string sha256;                            // of its stored bytes, 64 hex; "" when none
  size_t bytes = 0;                              // their size
  int inference = forest::kInferenceVersion;     // forest::kOldestInference..kInferenceVersion
  bool present() const { return forest != nullptr; }
};

struct MotionDatabase {
  std::string path;        // the file it was loaded from
  int schema_version = 0;  // PRAGMA user_version of the file
  DescriptorParams params;
  std::string identity;  // DatabaseIdentity() as stored in meta
  std::vector<Motion> motions;
  StoredJointModel joint_model;

  size_t frame_count() const;
};

// SHA-256 (hex) over the frames' canonical little-endian encoding (docs/database.md):
// per frame: index u32, descriptor length u32, descriptor u16s, 15 x 6 float32
// skeleton, then the statistics, then (only when has_live) the marker "LIVE" and the
// live skeleton as 15 x 6 float32, so frames without one hash as in schema 2, then
// (only when the projection is not empty) the marker "PROJ" and its u16 values, so
// frames without one hash as in schema 3. Equal for equal content on every machine
// (`code` picks the SHA-256 implementation, sha256.h; both give the same digest).
std::string ContentHash(const std::vector<MotionFrame>& frames, Sha256Code code = Sha256Code::kBest);

// 16 hex digits: SHA-256 over the params id, the sorted (uuid, revision,
// content_hash) of every motion and (only when there is one, so files without a model
// keep the identity of schema 4) the joint model's SHA-256. Two files with the same
// motions and model have the same identity, so a technician can compare appliances by
// it.
std::string DatabaseIdentity(const DescriptorParams& params, const std::vector<Motion>& motions,
                             const std::string& joint_model_sha256 = "");

// A new random (version 4) UUID.
std::string NewUuid();
// The current UTC time as "YYYY-MM-DDTHH:MM:SSZ".
std::string UtcNowIso8601();

}  // namespace depthcap
