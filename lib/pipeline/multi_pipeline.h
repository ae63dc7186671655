// MultiPipeline: one depth frame in, every user in it out, each with a stable id, its
// own 15 joints, recognised motion and enter/leave events.
//
// Per frame:
//   0. With options.background enabled, the learned empty room is removed first
//      (BackgroundModel, lib/segment/background.h): while it is learned no one is seen.
//   1. FindPeople (below): the people in the frame, nearest first, at most max_users.
//   2. ObservePerson (user_pipeline.h) for each: a person is seen when its descriptor
//      succeeds (as in LivePipeline). FindPeople's doubtful regions go to the tracker
//      too (Detection::doubtful: they only continue a user it follows) and are
//      described only when a user is matched to one.
//   3. MultiTracker (lib/track/tracker.h) on the seen people: user ids, enter/leave
//      with the hysteresis (PipelineOptions' enter_frames, leave_frames,
//      vanished_leave_frames), capacity.
//   4. Each user's own UserPipeline (matcher window, pose smoother, held output) gets
//      its person's observation, or none while it is missed (the held output).
//      A person not yet announced (the tracker's tentative track) is followed too, so
//      that a user's first frames fill its matcher window and smoothing as they do in
//      LivePipeline: the state belongs to the tracker's track (TrackerFrame::track_of),
//      tentative or announced, and goes with it.
//   5. A user lost with this frame gets a last record (change kLeft, not present, no
//      skeleton); its state goes.
// With one person in view (SegmentPeople finding nobody else) this gives
// LivePipeline's outputs bit for bit (SegmentPeople's one person is SegmentPerson's;
// the tracker's hysteresis is PresenceFilter's rule for each person), as long as the
// segmented person moves less than the tracker's gate (500 mm) between sightings and
// vanished_leave_frames is leave_frames (PresenceFilter has one rule for every miss;
// with the default, 15, a person missed mid-view, away from the image's side edges,
// is held up to 15 frames: lib/track/tracker.h), and as long as no doubtful region
// (a low box, say) lies within 500 mm of a person segmentation misses for a frame
// (the tracker continues the user on it).
// Where segmentation jumps farther for a frame (to another region of the room), the
// tracker takes the jump for someone else: the user is held (missed) and the jump
// starts a tentative track, where LivePipeline matched the jump as the user.
//
// The people finder is FindPeople: lib/segment's SegmentPeople (every person,
// nearest first, with a dropped count). Tests may give the constructor a finder of
// their own, to play scenes whose people are known.
//
// Model swap: SetModel() takes effect at the next Process(), for every user (each
// user's matcher window is reset; the users stay).
// Deterministic: the same frames and model give the same outputs, bit for bit.
// Thread-safety: one thread per MultiPipeline (the model may be shared).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/mask.h"
#include "lib/pipeline/matching_model.h"
#include "lib/pipeline/user_pipeline.h"
#include "lib/segment/background.h"
#include "lib/segment/people.h"
#include "lib/segment/segment.h"
#include "lib/track/tracker.h"

namespace depthcap {

// One person found in a frame.
struct FoundPerson {
  Mask mask;  // the frame's size; 1 = the person
  PersonStats stats;
  // A region segmentation doubted (PeopleSegmentation::doubtful): it may only
  // continue a user the tracker follows (Detection::doubtful).
  bool doubtful = false;
};

struct FoundPeople {
  // The people, nearest first (smallest median depth), at most max_people; then the
  // doubtful regions, nearest first, at most max_people.
  std::vector<FoundPerson> people;
  size_t dropped = 0;  // people found beyond max_people
};

// The people in `frame` by SegmentPeople, at most `max_people` (clamped to
// 1..kMaxSegmentPeople), then its doubtful regions; none for a malformed frame.
FoundPeople FindPeople(const DepthFrame& frame, const SegmenterOptions& options, int max_people);
using PeopleFinder = std::function<FoundPeople(const DepthFrame&, const SegmenterOptions&, int max_people)>;

// One user in one frame. `frame.change` is kEntered on the user's first frame (the
// tracker's announcement) and kLeft on the frame it is lost: then user_present is
// false and there is no skeleton.
struct UserOutput {
  int user_id = 0;  // >= 1, never used twice while the MultiPipeline lives
  PipelineOutput frame;
  // The person of this frame the user was matched to: an index into what the people
  // finder returned (nearest first); none while the user is missed (or has left).
  std::optional<size_t> person;
};

struct MultiOutput {
  uint64_t frame_number = 0;    // the frame's
  int64_t capture_time_us = 0;  // the frame's
  // The users present in this frame and those lost with it, by id.
  std::vector<UserOutput> users;
  size_t people_seen = 0;  // people found and described in this frame
  size_t dropped = 0;      // people left out in this frame: beyond max_users, or for the tracker's capacity

  size_t present_users() const;
};

class MultiPipeline {
 public:
  // max_users: at most this many users at once, kept within 1..kMaxTrackedUsers;
  // enter_frames and leave_frames below 1 count as 1. `finder`: FindPeople unless
  // given (tests).
  MultiPipeline(const PipelineOptions& options, int max_users, std::shared_ptr<const MatchingModel> model,
                PeopleFinder finder = FindPeople);
  ~MultiPipeline();

  void SetModel(std::shared_ptr<const MatchingModel> model);
  const std::shared_ptr<const MatchingModel>& model() const { return model_; }

  // Forgets every person followed (tracks, matcher windows, smoothing), announcing
  // no kLeft: the frames after it do not continue those before (a camera outage).
  // User ids keep counting up, so an id is never given twice while this lives. The
  // learned room stays (the same camera, reopened).
  void Reset();

  // One camera frame, at its own resolution: a frame wider than kWorkingWidth is
  // halved first (AtWorkingResolution, depth_frame.h), so masks and statistics are
  // the working frame's.
  MultiOutput Process(const DepthFrame& frame);

  int max_users() const { return max_users_; }
  // People left out since creation (the sum of every frame's `dropped`), for the heartbeat.
  uint64_t dropped_total() const { return dropped_total_; }

 private:
  void ApplyPendingModel();
  // A detection's person: its index among the people found, and its observation
  // (ObservePerson), made at once for a person, only once a user is matched to it for
  // a doubtful region (most are furniture, and most frames need none).
  struct Seen {
    size_t found = 0;
    PersonObservation observation;
    bool doubtful = false;  // a doubtful region's: never a tentative track's
    bool deferred = false;  // `observation` holds only the mask so far
    bool usable = true;     // false: the deferred observation could not be made
    PersonStats stats;      // for the deferred observation
  };
  // The detections of the people described and of the doubtful regions.
  std::vector<Detection> Observe(const DepthFrame& frame, std::vector<Seen>* seen, size_t* dropped);
  // The state of `track`, new for a track not followed before.
  UserPipeline& StateOf(uint64_t track);
  // Detection i's observation; null when a deferred one cannot be made.
  const PersonObservation* ObservationOf(const DepthFrame& frame, size_t i, std::vector<Seen>* seen) const;
  void Follow(const DepthFrame& frame, const TrackerFrame& tracked, std::vector<Seen>* seen, MultiOutput* out);

  PipelineOptions options_;
  int max_users_ = 1;
  PeopleFinder finder_;
  std::shared_ptr<const MatchingModel> model_, pending_;
  bool has_pending_ = false;
  MultiTracker tracker_;
  std::map<uint64_t, UserPipeline> states_;  // by track: every person followed, user or tentative
  uint64_t dropped_total_ = 0;
  DepthFrame working_;  // a frame wider than kWorkingWidth, halved (storage reused)
  BackgroundModel background_;
  DepthFrame foreground_;  // the working frame without the learned room (storage reused)
};

}  // namespace depthcap
