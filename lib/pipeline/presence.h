// PresenceFilter: whether a user is present, from per-frame "person seen" with a
// small hysteresis, so one missed or one spurious frame does not make a user leave
// or appear.
//
// A user enters after `enter_frames` consecutive frames with a person seen, and
// leaves after `leave_frames` consecutive frames without. Values below 1 count as 1.
// Thread-safety: a plain value; one thread.
#pragma once

namespace depthcap {

enum class PresenceChange { kNone, kEntered, kLeft };

class PresenceFilter {
 public:
  PresenceFilter(int enter_frames, int leave_frames);
  // Feeds one frame; says whether the user entered or left with it.
  PresenceChange Update(bool seen);
  bool present() const { return present_; }
  void Reset();

 private:
  int enter_frames_, leave_frames_;
  int run_ = 0;  // consecutive frames disagreeing with present_
  bool present_ = false;
};

}  // namespace depthcap
