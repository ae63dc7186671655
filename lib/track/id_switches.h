// IdSwitchCounter: how often a tracker's user ids change under the same true person,
// for tests and evaluations with exact truth (synthetic scenes, labelled recordings).
//
// Per frame it takes, for each detection given to the tracker, the index of the true
// person it belongs to (kNoPerson for clutter), and the tracker's output for that
// frame. A true person is covered in a frame when a user matched one of its
// detections. An id switch (CLEAR MOT's IDSW) is a frame where a person is covered by
// a user other than the one that covered it last; the first user of a person is no
// switch, nor is a frame uncovered. A person who leaves and comes back under a new id
// therefore counts one switch: that is the tracker's rule, and the test says so.
// When one person is covered by two users in a frame (two detections of one
// person), the lower id counts.
//
// Thread-safety: a plain value; one thread.
#pragma once

#include <cstddef>
#include <map>
#include <span>

#include "lib/core/status.h"
#include "lib/track/tracker.h"

namespace depthcap {

inline constexpr int kNoPerson = -1;

class IdSwitchCounter {
 public:
  // InvalidArgument, counting nothing, when a user's matched index is not below
  // truth_person.size() or a person index is below kNoPerson.
  Status AddFrame(std::span<const int> truth_person, const TrackerFrame& frame);

  size_t switches() const { return switches_; }
  size_t covered() const { return covered_; }  // (person, frame) pairs with a user
  size_t missed() const { return missed_; }    // (person, frame) pairs with a detection but no user
  size_t frames() const { return frames_; }

 private:
  std::map<int, int> last_user_;  // true person -> the user that covered it last
  size_t switches_ = 0, covered_ = 0, missed_ = 0, frames_ = 0;
};

}  // namespace depthcap
