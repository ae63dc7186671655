#include "lib/pipeline/presence.h"

#include <algorithm>

namespace depthcap {

PresenceFilter::PresenceFilter(int enter_frames, int leave_frames)
    : enter_frames_(std::max(1, enter_frames)), leave_frames_(std::max(1, leave_frames)) {}

PresenceChange PresenceFilter::Update(bool seen) {
  if (seen == present_) {
    run_ = 0;
    return PresenceChange::kNone;
  }
  ++run_;
  if (run_ < (present_ ? leave_frames_ : enter_frames_)) return PresenceChange::kNone;
  present_ = seen;
  run_ = 0;
  return present_ ? PresenceChange::kEntered : PresenceChange::kLeft;
}

void PresenceFilter::Reset() {
  run_ = 0;
  present_ = false;
}

}  // namespace depthcap
