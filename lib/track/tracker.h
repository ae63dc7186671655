// MultiTracker: several people at once. Per frame, the person detections of
// segmentation in; per tracked user a stable id, the detection it matched, and
// enter/leave events out.
//
// Ids: users are numbered 1, 2, 3, ... in the order they are announced; an id is never
// used again while the tracker lives (as OSCeleton does: a person who leaves and comes
// back is a new user with a new id). Detections that have not yet been announced
// (tentative) have no id.
//
// Hysteresis (PresenceFilter's rule, lib/pipeline/presence.h, for each person): a new
// person is announced (kEntered) on the enter_frames-th consecutive frame it is seen;
// a tentative person missed once before that is forgotten. An announced user is lost
// (kLeft) on the leave_frames-th frame it is not seen in the open; while fewer frames
// are missed it stays a user (with no detection). The defaults are LiveOptions'
// (PipelineOptions, lib/pipeline/user_pipeline.h): enter 2, leave 5, so one missed frame loses no one.
// leave_frames holds for a user last seen at the image's left or right edge
// (Detection::at_side_edge): people leave the view sideways. A user last seen clear
// of both edges, missed in the open with no detection within gate_mm of where they
// were last seen or are predicted, vanished: segmentation lost them mid-view, or they
// walked out of the depth range. Such a user is lost on the vanished_leave_frames-th
// miss, so a person segmentation misses for a few frames keeps their id. (A detection
// near their place, taken by another track, makes the miss an open one again: more
// likely a piece of that person than someone gone.)
// A miss is not in the open when the user's prediction lies behind a detection at
// least 150 mm nearer (the line of sight to it passes within 450 mm of that
// detection's centroid, at that detection's depth): in the tests' synthetic scenes,
// people crossing at walking pace hide the one behind for about 5 frames; one
// overtaking another behind them stays hidden longer.
// Such a user is lost only after hidden_leave_frames frames unseen in all.
// A tentative person within min_new_user_distance_mm of an announced user (on the
// floor: centroid x and median depth, from where the user was last seen) is not
// announced while it stays that near: it is more likely a piece of that user that
// segmentation split off, or the furniture beside them, than someone standing closer
// than shoulder to shoulder. It is announced once it is farther, or the user is lost.
// A doubtful detection (Detection::doubtful: a region segmentation found too low or
// too like furniture for a new person, such as someone bending) never starts a track
// and takes no capacity; after the association below, the users left unpaired and
// seen within the last 3 frames are paired with the doubtful detections as in step
// 3, within gate_mm, so a person who bends keeps their id. A user is continued so for
// at most doubtful_hold_frames frames after their last ordinary sighting, then missed.
//
// Association, each frame:
//   1. Capacity: at most max_users detections take part, the nearest ones (smallest
//      median depth; ties by input order); the others are dropped.
//   2. Each track (tentative or user) predicts where it is now with a constant
//      velocity: its last seen position plus its velocity (mm per frame) times the
//      frames since it was seen, so a person hidden for a few frames (one walking
//      behind another) is looked for where it has walked to.
//      A person partly hidden behind a nearer one is seen only beside it: the
//      centroid then moves with the edge of the one in front, not with the person.
//      Such a detection (cut: a detection at least 150 mm nearer overlaps its rows
//      and its columns, or leaves a gap of at most 2 px + 5% of its box height, the
//      depth camera's shadow band) moves the track but does not measure its
//      velocity: the velocity is measured between anchor sightings, over the frames
//      between them, and a cut sighting is an anchor only while the track has not
//      been seen whole since it started. Nor does a sighting whose area (pixels times
//      median depth squared) differs from the anchor's by more than 1.4 times either
//      way, away from the image's side edges: a piece of the room merged with the
//      person, or a part of them split off (the centroid jumps; the person did not).
//   3. Tracks and detections are paired by AssignGated (assignment.h): distance in mm
//      between the detection's position and the prediction or where the track was
//      last seen, whichever is nearer (a one-frame jump of a centroid leaves a velocity
//      that carries the prediction away from someone standing still); pairs farther
//      than the track's gate never; the most pairs, then the smallest total distance. The gate
//      is gate_mm for a track seen last frame and grows by gate_growth_mm per further
//      frame unseen, up to max_gate_mm: the longer someone is hidden, the farther from
//      the prediction they may come out (a person walking behind two others).
//      Users first: the announced users are paired so, then the tentative tracks
//      with the detections no user took, so a tentative track (a piece of a user
//      that segmentation split off for a frame or two) never takes the whole user
//      from them when the person comes back whole.
//   4. Unpaired detections start tentative tracks, nearest first, while there are
//      fewer than max_users tracks; the rest are dropped too.
// A detection's position is (centroid x, centroid y, median depth), mm, camera frame:
// the median depth is steadier than the centroid's z when part of a person is hidden.
// Velocities assume a steady frame rate (per frame, not per microsecond).
//
// Deterministic: the same detections give the same output on every machine.
// Cost: O(max_users^3 + max_users * detections) per frame, no allocation besides
// the output's vectors.
// Thread-safety: a plain value; one thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lib/core/depth_frame.h"
#include "lib/core/status.h"

namespace depthcap {

inline constexpr int kMaxTrackedUsers = 6;

// Bounds of a person's pixels, inclusive, pixels.
struct PixelBox {
  int min_u = 0, min_v = 0, max_u = 0, max_v = 0;
};

// One person found by segmentation in one frame (PersonStats' fields,
// lib/segment/segment.h). The tracker uses centroid_mm.x, .y and median_depth_mm to
// follow the person and the box to tell when it is partly hidden; the pixel count is
// carried for the caller.
struct Detection {
  Point3 centroid_mm;            // mean 3D point of the person's pixels, mm, camera frame
  uint16_t median_depth_mm = 0;  // over the person's pixels with a reading; > 0
  PixelBox box;                  // min <= max
  size_t pixel_count = 0;
  // The box reaches the image's first or last kSideEdgePx columns (AtSideEdge): the
  // person may be leaving the view sideways.
  bool at_side_edge = false;
  // A region segmentation doubted (too low, or too like furniture, to be a new
  // person): it only continues an announced user the other detections left
  // unpaired, never a tentative track nor a new one; it takes no capacity, is never
  // dropped, and hides or cuts nobody.
  bool doubtful = false;
};

inline constexpr int kSideEdgePx = 2;

// Whether a box reaches the first or last kSideEdgePx columns of an image `width` px wide.
inline bool AtSideEdge(const PixelBox& box, int width) {
  return box.min_u < kSideEdgePx || box.max_u >= width - kSideEdgePx;
}

struct TrackerOptions {
  int max_users = 4;       // 1..kMaxTrackedUsers; tracks (tentative or users) at once
  int enter_frames = 2;    // >= 1: consecutive frames seen before a user is announced
  int leave_frames = 5;    // >= 1: consecutive frames unseen before a user is lost
  double gate_mm = 500.0;  // > 0, finite: farthest a detection may lie from a prediction
  // >= 0, finite: the gate's growth per frame a track has been unseen beyond the first
  // (a walking person: about 50 mm per frame at 30 fps)
  double gate_growth_mm = 50.0;
  double max_gate_mm = 2000.0;  // >= gate_mm, finite: the gate's largest
  // >= leave_frames: frames unseen before a user hidden behind a nearer one is lost
  int hidden_leave_frames = 30;
  // leave_frames..hidden_leave_frames: frames unseen before a user missed in the open
  // while last seen clear of the image's side edges is lost
  int vanished_leave_frames = 15;
  // >= 0, finite (0: none): a tentative person this near an announced user (x and
  // depth, mm) waits to be announced
  double min_new_user_distance_mm = 350.0;
  // >= 0: a user is continued on doubtful detections for at most this many frames
  // in a row (0: never); then they count as missed (a person bends or crouches for
  // a second or two; a user held longer on a low region is more likely furniture
  // where they were)
  int doubtful_hold_frames = 60;
};

// OK, or InvalidArgument naming the option, its value and the allowed range.
Status ValidateTrackerOptions(const TrackerOptions& options);

// An announced user in one frame.
struct TrackedUser {
  int id = 0;                     // >= 1
  uint64_t track = 0;             // the track it is (TrackerFrame::track_of)
  std::optional<size_t> matched;  // index into this frame's detections; none when missed
  Point3 position_mm;             // the matched detection's position, else the prediction
  Point3 velocity_mm;             // per frame
  int frames_unseen = 0;          // 0 when matched; then 1 .. hidden_leave_frames - 1
};

enum class TrackEventKind { kEntered, kLeft };

struct TrackEvent {
  TrackEventKind kind = TrackEventKind::kEntered;
  int user_id = 0;
};

struct TrackerFrame {
  std::vector<TrackedUser> users;  // the announced users still present, by id
  std::vector<TrackEvent> events;  // this frame's: kLeft first, then kEntered, each by id
  size_t dropped = 0;              // detections left out for capacity this frame
  // Per detection of this frame: the track it went to, tentative or a user's (>= 1,
  // the same from frame to frame while the track lives, never reused), or 0 when it
  // was dropped. A caller keeps per-person state by it from a person's first frame on.
  std::vector<uint64_t> track_of;
};

class MultiTracker {
 public:
  // InvalidArgument when the options are refused (ValidateTrackerOptions).
  static Result<MultiTracker> Create(const TrackerOptions& options);

  // Feeds one frame's detections (any number, any order). InvalidArgument, with the
  // tracker unchanged, when a detection has a non-finite centroid, a median depth of
  // 0 or a box whose min exceeds its max; the message names the detection's index.
  Result<TrackerFrame> Update(std::span<const Detection> detections);

  // Forgets every track and user, announcing no kLeft; ids keep counting up (they are
  // never reused).
  void Reset() { tracks_.clear(); }

  const TrackerOptions& options() const { return options_; }
  // Detections dropped for capacity since creation (for the heartbeat).
  uint64_t dropped_total() const { return dropped_total_; }
  // Users announced since creation; the next user's id is this plus one.
  int users_announced() const { return last_id_; }

 private:
  struct Track {
    uint64_t key = 0;  // TrackerFrame::track_of
    int id = 0;        // 0 while tentative
    Point3 position;   // where last seen
    Point3 velocity;   // mm per frame
    bool has_velocity = false;
    Point3 anchor;           // the sighting the velocity is measured from
    double anchor_area = 0;  // its AreaOf
    bool has_anchor = false;
    bool anchor_whole = false;  // the anchor was not cut
    int since_anchor = 0;       // frames from the anchor to the last sighting
    int open_misses = 0;        // of the `unseen` frames, those not hidden behind anyone
    bool at_side_edge = false;  // the last sighting was (Detection::at_side_edge)
    int seen_run = 0;           // consecutive frames seen
    int doubtful_run = 0;       // of those, the last ones seen on doubtful detections
    int unseen = 0;             // consecutive frames not seen
    int detection = -1;         // this frame's detection, -1 = none
  };
  struct Kept;  // the detections taking part this frame, and which are cut

  explicit MultiTracker(const TrackerOptions& options);
  static Kept Nearest(std::span<const Detection> detections, size_t limit);
  static Point3 Predict(const Track& t);
  std::array<int, kMaxTrackedUsers> Associate(std::span<const Detection> detections, const Kept& kept) const;
  std::array<int, kMaxTrackedUsers> AssociateDoubtful(std::span<const Detection> detections,
                                                      const std::array<int, kMaxTrackedUsers>& pairs) const;
  void Step(std::span<const Detection> detections, const Kept& kept, TrackerFrame& out);
  void StartTrack(std::span<const Detection> detections, size_t index, bool cut, TrackerFrame& out);
  static void Match(Track& t, const Detection& d, bool cut);
  // A miss: behind a nearer detection (BehindSomeone); in the open; or vanished: in the
  // open, last seen clear of the side edges, and no detection within gate_mm of where
  // it was last seen or is predicted (its place is empty, not taken by someone else).
  enum class MissKind { kBehind, kOpen, kVanished };
  MissKind KindOfMiss(const Track& t, std::span<const Detection> detections, const Kept& kept) const;
  bool Miss(Track& t, MissKind kind, TrackerFrame& out);  // false: the track is gone
  void Announce(Track& t, TrackerFrame& out);
  // Whether tentative track t is within min_new_user_distance_mm of an announced user.
  bool NearAUser(const Track& t) const;
  void Report(size_t detections, TrackerFrame& out) const;

  TrackerOptions options_;
  std::vector<Track> tracks_;  // in the order they were started
  uint64_t dropped_total_ = 0;
  uint64_t last_key_ = 0;
  int last_id_ = 0;
};

}  // namespace depthcap
