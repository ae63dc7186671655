// The frames of an MSR Action3D sequence with their ground truth, for the commands
// that score or train on them (eval-skeleton, train-pose).
#pragma once

#include <cstddef>
#include <functional>

#include "lib/core/depth_frame.h"
#include "lib/core/skeleton.h"
#include "lib/io/msr_action3d.h"

namespace depthcap::app {

// Reads `seq` (depth .mat and skeleton3D.txt) and calls visit(frame, truth) for every
// `step`-th frame both files hold, in order; truth is the dataset's skeleton in the
// frame's camera (MsrToSkeleton), which may lack joints. False when a file cannot be
// read: each error is printed on stderr as "depthcap COMMAND: <error naming the file>".
// REQUIRES: step >= 1.
bool ForEachMsrFrame(const char* command, const MsrSequence& seq, size_t step,
                     const std::function<void(const DepthFrame& frame, const Skeleton& truth)>& visit);

}  // namespace depthcap::app
