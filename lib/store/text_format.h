// The portable export format of a motion database: plain text, one record per line,
// fields separated by single spaces (docs/database.md has the full grammar):
//
//   depthcap-motions <1, or 2 with a joint model>
//   params <DescriptorParamsId> <M> <K> <both_signs 0|1>
//   [joint-model <sha256 hex> <inference> <the model's bytes, base64 (RFC 4648)>]
//   motion <uuid> <revision> <fps> <frames> <created_at> <content_hash> <name> <action> <source>
//   frame <index> <K descriptor values> <15 x (x y z u v confidence)> <pixel_count>
//         <min_u> <min_v> <max_u> <max_v> <centroid_u> <centroid_v> <median_depth_mm>
//         <centroid_x_mm> <centroid_y_mm> <centroid_z_mm>
//         [live <15 x (x y z u v confidence)>] [projection <32 values, side then top>]
//   end <motion count>
//
// Text fields are percent-encoded (%20 for a space, ...); floats are written with 9
// significant digits, so float32 values and therefore the content hashes survive the
// round trip exactly. Readers check every count and every content hash.
#pragma once

#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/store/motion.h"

namespace depthcap {

// The joint model's line only when it is present (its bytes are SerializeForest() of
// the loaded forest, the stored bytes again: model_bytes.h round-trips).
std::string ExportText(const DescriptorParams& params, const std::vector<Motion>& motions,
                       const StoredJointModel& joint_model = {});

struct ImportedMotions {
  DescriptorParams params;
  std::vector<Motion> motions;
  StoredJointModel joint_model;  // checked against its hash and parsed
};

// Parses ExportText() output; Corruption naming `source` and the line number on any
// malformed line, a missing end line or a content hash that does not match;
// NotSupported for a joint model of an inference this depthcap does not run, and for
// a version 1 file's joint-model line (written before the line named its inference).
Result<ImportedMotions> ParseExportText(const std::string& text, const std::string& source);

std::string PercentEncode(const std::string& text);
std::string PercentDecode(const std::string& text);

}  // namespace depthcap
