// Recordings to enroll, and the loop that enrolls them one after the other: what
// `depthcap db enroll` writes into a database and what eval-multi enrolls in memory.
//
// Thread-safety: one thread.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/enroll/enroll.h"
#include "lib/io/msr_action3d.h"
#include "lib/store/motion.h"

namespace depthcap::app {

// One recording to enroll: how to open it, what to call it, and its file for messages.
struct EnrollItem {
  std::function<Result<std::unique_ptr<EnrollmentSource>>()> open;
  MotionLabel label;
  std::string where;
};

// An MSR Action3D recording (lib/enroll/msr_source.h): its depth .mat and skeleton
// file, under `label`.
EnrollItem MsrItem(const std::string& depth_path, const std::string& skeleton_path, MotionLabel label);
// A listed sequence, labelled MsrLabel(seq).
EnrollItem MsrItem(const MsrSequence& seq);

// What EnrollEach does with each item: `relabel` (when set) may change the item's
// label first (its index, the label); `put` takes the enrolled motion, and its error
// ends the loop.
struct EnrollSink {
  std::function<void(size_t, MotionLabel*)> relabel;
  std::function<Status(Motion)> put;
};

// Opens and enrolls every item in order, with a progress bar titled `title` on the
// terminal, handing each motion to sink.put; the frames' statistics summed into
// *total when given. The first error (opening, enrolling: with the item's file; or
// put's) ends it.
Status EnrollEach(const std::vector<EnrollItem>& items, const EnrollOptions& options, const std::string& title,
                  const EnrollSink& sink, EnrollStats* total = nullptr);

}  // namespace depthcap::app
