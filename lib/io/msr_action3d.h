// Readers for MSR Action3D (Li, Zhang, Liu, Microsoft Research 2010): depth sequences
// (MATLAB v5 .mat), their ground-truth skeletons (skeleton3D.txt), and the layout of a
// dataset folder (depth/ and skeleton/). See ../shared/data/README.md.
//
// Every reader returns a Status naming the file and what is wrong with it (truncated,
// wrong type, wrong shape, a bad line) and never crashes on bad input.
#pragma once

#include <array>
#include <set>
#include <string>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/io/depth_sequence.h"

namespace depthcap {

// MSR depth units: about 194 per metre (5.15 mm each), fitted against the skeletons.
inline constexpr double kMsrDepthUnitsPerMetre = 194.0;
inline constexpr double kMsrFps = 15.0;
inline constexpr int kMsrWidth = 320;
inline constexpr int kMsrHeight = 240;

// Reads aAA_sSS_eEE_sdepth.mat: variable `depth`, class double, 240 x 320 x T
// (rows, columns, frames). Depth is converted to mm (rounded); the frames carry
// Intrinsics::KinectV1(320, 240), frame numbers from 0 and capture times at 15 fps.
Result<DepthSequence> ReadMsrDepth(const std::string& path);

// One MSR skeleton: 20 joints, metres, camera frame, each with a confidence.
struct MsrJoint {
  float x = 0, y = 0, z = 0;  // metres
  float confidence = 0;
};
using MsrSkeleton = std::array<MsrJoint, 20>;

// Reads aAA_sSS_eEE_skeleton3D.txt: T*20 lines "x y z confidence".
Result<std::vector<MsrSkeleton>> ReadMsrSkeletons(const std::string& path);

// Maps the dataset's 20 joints onto depthcap's 15 (hands = the dataset's hands, feet
// = its feet, torso = its spine), in mm, with pixel positions from `k`.
Skeleton MsrToSkeleton(const MsrSkeleton& msr, const Intrinsics& k);

// One sequence of a dataset folder.
struct MsrSequence {
  int action = 0;      // 1..20
  int subject = 0;     // 1..10
  int repetition = 0;  // 1..3
  std::string depth_path;
  std::string skeleton_path;
  std::string name() const;  // "a01_s01_e01"
};

// Parses "aAA_sSS_eEE" (MSR's naming) at the start of `stem` into the action, subject
// and repetition of *out; false when it does not fit.
bool ParseMsrSequenceName(const std::string& stem, MsrSequence* out);

// Lists the sequences of DIR/depth/*_sdepth.mat that also have DIR/skeleton/
// *_skeleton3D.txt, sorted by action, subject, repetition. An error when DIR lacks
// either folder or holds no sequence. When `unpaired` is given, it receives the file
// names of the depth files left out (no skeleton file, or not named as MSR names its
// files), sorted.
Result<std::vector<MsrSequence>> ListMsrSequences(const std::string& dir, std::vector<std::string>* unpaired = nullptr);

// The same, keeping only the sequences of `subjects` (empty: every subject), and in
// *unpaired only the depth files of those subjects (and those not named as MSR's).
// NotFound when none of the chosen subjects has a sequence.
Result<std::vector<MsrSequence>> ListMsrSequences(const std::string& dir, const std::set<int>& subjects,
                                                  std::vector<std::string>* unpaired = nullptr);

// The MSR action names, 1-based ("high arm wave" ... "pick up and throw").
const char* MsrActionName(int action);

}  // namespace depthcap
