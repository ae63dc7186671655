#include "lib/track/tracker.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "lib/track/assignment.h"

namespace depthcap {
namespace {

static_assert(kMaxTrackedUsers <= static_cast<int>(kMaxAssignSize), "a track is a row of the assignment");

// Share of a newly measured velocity taken into the estimate (the rest is the old
// one): halves a one-frame jump of a centroid, follows a steady walk exactly.
constexpr float kVelocityGain = 0.5f;

Point3 Add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 Sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 Scale(const Point3& a, float s) { return {a.x * s, a.y * s, a.z * s}; }

double Distance(const Point3& a, const Point3& b) {
  const double dx = static_cast<double>(a.x) - b.x, dy = static_cast<double>(a.y) - b.y,
               dz = static_cast<double>(a.z) - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// How far a sighting lies from a track: from its prediction or from where it was last
// seen, whichever is nearer. A one-frame jump of a centroid (a piece of the room merged
// with the person) leaves a velocity that carries the prediction away from someone
// standing still; where they were last seen still finds them.
double DistanceFromTrack(const Point3& predicted, const Point3& last_seen, const Point3& seen) {
  return std::min(Distance(predicted, seen), Distance(last_seen, seen));
}

// A person's area facing the camera, in units of mm^2: pixels times depth squared
// (a pixel covers z^2 / (fx fy) mm^2; the intrinsics cancel in a ratio).
double AreaOf(const Detection& d) {
  const double z = d.median_depth_mm;
  return static_cast<double>(d.pixel_count) * z * z;
}

// A sighting whose area differs from the track's anchor by more than this factor,
// either way, within the view: a piece of the room merged with the person, or part
// of them split off, not the person moving (a person's area changes by a few percent
// per frame, not by half).
constexpr double kMergeGrowth = 1.4;

bool AreaJumped(double anchor_area, const Detection& d) {
  if (d.at_side_edge || !(anchor_area > 0)) return false;  // entering or leaving sideways
  const double a = AreaOf(d);
  return a > kMergeGrowth * anchor_area || a * kMergeGrowth < anchor_area;
}

// The position the tracker follows: centroid x and y, median depth.
Point3 PositionOf(const Detection& d) {
  return {d.centroid_mm.x, d.centroid_mm.y, static_cast<float>(d.median_depth_mm)};
}

// A track's cost for detection d in an assignment: DistanceFromTrack, or infinity
// beyond `gate` (never paired).
double GatedCost(const Point3& predicted, const Point3& last_seen, const Detection& d, double gate) {
  const double mm = DistanceFromTrack(predicted, last_seen, PositionOf(d));
  return mm <= gate ? mm : std::numeric_limits<double>::infinity();
}

// A cut detection: a nearer one (by kFrontGapMm) shares its rows and touches or
// overlaps its columns, within the shadow band a depth camera leaves beside a nearer
// object. The band is f * b * (1/z_front - 1/z) px for a baseline b (Kinect: 75 mm)
// and a person's box about f * 1700 mm / z px high, so kTouchShare of the height
// covers it while the one in front is at least half as far as the one behind.
constexpr int kFrontGapMm = 150;
constexpr int kTouchPx = 2;
constexpr double kTouchShare = 0.05;

bool InFront(const Detection& front, const Detection& d) {
  if (front.median_depth_mm + kFrontGapMm > d.median_depth_mm) return false;
  const PixelBox &a = front.box, &b = d.box;
  if (a.max_v < b.min_v || b.max_v < a.min_v) return false;
  const int gap = std::max(a.min_u - b.max_u, b.min_u - a.max_u);  // < 0: overlap
  return gap <= kTouchPx + static_cast<int>(kTouchShare * (b.max_v - b.min_v + 1));
}

bool IsCut(std::span<const Detection> detections, size_t i) {
  for (size_t j = 0; j < detections.size(); ++j) {
    if (j != i && !detections[j].doubtful && InFront(detections[j], detections[i])) return true;
  }
  return false;
}

// Whether a track predicted at `p` is hidden behind a detection at least kFrontGapMm
// nearer: the line of sight to p passes within kHideReachMm of that detection's
// centroid, at its depth (half a person's width each, and the shadow band).
constexpr double kHideReachMm = 450;

bool BehindSomeone(std::span<const Detection> detections, const Point3& p) {
  if (!(p.z > 0)) return false;
  for (const Detection& d : detections) {
    const double z = d.median_depth_mm;
    if (d.doubtful || z + kFrontGapMm > p.z) continue;
    if (std::fabs(p.x * z / p.z - d.centroid_mm.x) <= kHideReachMm) return true;
  }
  return false;
}

bool Nearer(const Detection& a, size_t ia, const Detection& b, size_t ib) {
  return a.median_depth_mm != b.median_depth_mm ? a.median_depth_mm < b.median_depth_mm : ia < ib;
}

Status CheckDetections(std::span<const Detection> detections) {
  for (size_t i = 0; i < detections.size(); ++i) {
    const Point3& c = detections[i].centroid_mm;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) {
      return Status::InvalidArgument("tracker: detection " + std::to_string(i) + ": centroid is not finite");
    }
    if (detections[i].median_depth_mm == 0) {
      return Status::InvalidArgument("tracker: detection " + std::to_string(i) + ": median depth 0 mm (no reading)");
    }
    const PixelBox& b = detections[i].box;
    if (b.min_u > b.max_u || b.min_v > b.max_v) {
      return Status::InvalidArgument("tracker: detection " + std::to_string(i) + ": box min exceeds max");
    }
  }
  return Status::Ok();
}

Status RangeError(const char* name, const std::string& value, const char* allowed) {
  return Status::InvalidArgument(std::string("tracker option ") + name + " = " + value + ": must be " + allowed);
}

// AssignGated over the announced users' rows, then over the tentative tracks' rows
// and the columns no user took: a tentative track never takes a user's detection.
std::array<int, kMaxTrackedUsers> UsersFirst(const CostMatrix& m, const std::array<bool, kMaxTrackedUsers>& user,
                                             double gate) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  CostMatrix users = m, tentative = m;
  for (size_t r = 0; r < m.rows; ++r)
    for (size_t c = 0; c < m.cols; ++c) (user[r] ? tentative : users).at(r, c) = kNever;
  std::array<int, kMaxTrackedUsers> pairs = AssignGated(users, gate);
  for (size_t r = 0; r < m.rows; ++r) {
    if (pairs[r] == kUnassigned) continue;
    for (size_t q = 0; q < m.rows; ++q) tentative.at(q, static_cast<size_t>(pairs[r])) = kNever;
  }
  const std::array<int, kMaxTrackedUsers> rest = AssignGated(tentative, gate);
  for (size_t r = 0; r < m.rows; ++r)
    if (!user[r]) pairs[r] = rest[r];
  return pairs;
}

}  // namespace

Status ValidateTrackerOptions(const TrackerOptions& o) {
  if (o.max_users < 1 || o.max_users > kMaxTrackedUsers) {
    return RangeError("max_users", std::to_string(o.max_users), "1 to 6");
  }
  if (o.enter_frames < 1) return RangeError("enter_frames", std::to_string(o.enter_frames), "at least 1");
  if (o.leave_frames < 1) return RangeError("leave_frames", std::to_string(o.leave_frames), "at least 1");
  if (!std::isfinite(o.gate_mm) || o.gate_mm <= 0) {
    return RangeError("gate_mm", std::to_string(o.gate_mm), "a finite distance above 0 mm");
  }
  if (!std::isfinite(o.gate_growth_mm) || o.gate_growth_mm < 0) {
    return RangeError("gate_growth_mm", std::to_string(o.gate_growth_mm), "a finite distance of at least 0 mm");
  }
  if (!std::isfinite(o.max_gate_mm) || o.max_gate_mm < o.gate_mm) {
    return RangeError("max_gate_mm", std::to_string(o.max_gate_mm),
                      ("a finite distance of at least gate_mm (" + std::to_string(o.gate_mm) + ")").c_str());
  }
  if (o.hidden_leave_frames < o.leave_frames) {
    return RangeError("hidden_leave_frames", std::to_string(o.hidden_leave_frames),
                      ("at least leave_frames (" + std::to_string(o.leave_frames) + ")").c_str());
  }
  if (!std::isfinite(o.min_new_user_distance_mm) || o.min_new_user_distance_mm < 0) {
    return RangeError("min_new_user_distance_mm", std::to_string(o.min_new_user_distance_mm),
                      "a finite distance of at least 0 mm");
  }
  if (o.doubtful_hold_frames < 0) {
    return RangeError("doubtful_hold_frames", std::to_string(o.doubtful_hold_frames), "at least 0");
  }
  if (o.vanished_leave_frames < o.leave_frames || o.vanished_leave_frames > o.hidden_leave_frames) {
    return RangeError("vanished_leave_frames", std::to_string(o.vanished_leave_frames),
                      ("leave_frames (" + std::to_string(o.leave_frames) + ") to hidden_leave_frames (" +
                       std::to_string(o.hidden_leave_frames) + ")")
                          .c_str());
  }
  return Status::Ok();
}

// The nearest detections that take part this frame (indices, nearest first).
struct MultiTracker::Kept {
  std::array<size_t, kMaxTrackedUsers> index{};
  std::array<bool, kMaxTrackedUsers> cut{};
  size_t count = 0;
};

MultiTracker::MultiTracker(const TrackerOptions& options) : options_(options) {
  tracks_.reserve(static_cast<size_t>(options.max_users));
}

Result<MultiTracker> MultiTracker::Create(const TrackerOptions& options) {
  DEPTHCAP_RETURN_IF_ERROR(ValidateTrackerOptions(options));
  return MultiTracker(options);
}

// The `limit` nearest detections by median depth, ties by index, nearest first; no
// doubtful one.
MultiTracker::Kept MultiTracker::Nearest(std::span<const Detection> detections, size_t limit) {
  Kept k;
  for (size_t i = 0; i < detections.size(); ++i) {
    if (detections[i].doubtful) continue;
    size_t at = k.count;
    while (at > 0 && Nearer(detections[i], i, detections[k.index[at - 1]], k.index[at - 1])) --at;
    if (at >= limit) continue;
    const size_t last = std::min(k.count, limit - 1);
    for (size_t j = last; j > at; --j) k.index[j] = k.index[j - 1];
    k.index[at] = i;
    k.count = std::min(k.count + 1, limit);
  }
  for (size_t c = 0; c < k.count; ++c) k.cut[c] = IsCut(detections, k.index[c]);
  return k;
}

Point3 MultiTracker::Predict(const Track& t) {
  return Add(t.position, Scale(t.velocity, static_cast<float>(t.unseen + 1)));
}

void MultiTracker::Match(Track& t, const Detection& d, bool cut) {
  const Point3 seen = PositionOf(d);
  t.since_anchor += t.unseen + 1;
  t.position = seen;
  t.at_side_edge = d.at_side_edge;
  t.unseen = 0;
  t.open_misses = 0;
  ++t.seen_run;
  t.doubtful_run = d.doubtful ? t.doubtful_run + 1 : 0;
  if (cut && t.anchor_whole) return;                         // a cut centroid moves with the cut, not the person
  if (t.has_anchor && AreaJumped(t.anchor_area, d)) return;  // merged or split: not the person moving
  if (t.has_anchor) {
    const Point3 measured = Scale(Sub(seen, t.anchor), 1.0f / static_cast<float>(t.since_anchor));
    t.velocity = t.has_velocity ? Add(t.velocity, Scale(Sub(measured, t.velocity), kVelocityGain)) : measured;
    t.has_velocity = true;
  }
  t.anchor = seen;
  t.anchor_area = AreaOf(d);
  t.has_anchor = true;
  t.anchor_whole = !cut;
  t.since_anchor = 0;
}

bool MultiTracker::Miss(Track& t, MissKind kind, TrackerFrame& out) {
  t.detection = -1;
  t.seen_run = 0;
  ++t.unseen;
  if (kind != MissKind::kBehind) ++t.open_misses;
  if (t.id == 0) return false;  // tentative: seen frames must be consecutive
  const int open_limit = kind == MissKind::kVanished ? options_.vanished_leave_frames : options_.leave_frames;
  if (t.open_misses < open_limit && t.unseen < options_.hidden_leave_frames) return true;
  out.events.push_back({TrackEventKind::kLeft, t.id});
  return false;
}

bool MultiTracker::NearAUser(const Track& t) const {
  const double limit = options_.min_new_user_distance_mm;
  for (const Track& u : tracks_) {
    if (u.id == 0) continue;
    const double dx = t.position.x - u.position.x, dz = t.position.z - u.position.z;
    if (dx * dx + dz * dz < limit * limit) return true;
  }
  return false;
}

void MultiTracker::Announce(Track& t, TrackerFrame& out) {
  t.id = ++last_id_;
  out.events.push_back({TrackEventKind::kEntered, t.id});
}

std::array<int, kMaxTrackedUsers> MultiTracker::Associate(std::span<const Detection> detections,
                                                          const Kept& kept) const {
  CostMatrix m;
  m.rows = tracks_.size();
  m.cols = kept.count;
  for (size_t r = 0; r < m.rows; ++r) {
    const Point3 predicted = Predict(tracks_[r]);
    const double gate = std::min(options_.max_gate_mm,
                                 options_.gate_mm + options_.gate_growth_mm * static_cast<double>(tracks_[r].unseen));
    for (size_t c = 0; c < m.cols; ++c)
      m.at(r, c) = GatedCost(predicted, tracks_[r].position, detections[kept.index[c]], gate);
  }
  std::array<bool, kMaxTrackedUsers> user{};
  for (size_t r = 0; r < m.rows; ++r) user[r] = tracks_[r].id != 0;
  return UsersFirst(m, user, options_.max_gate_mm);
}

MultiTracker::MissKind MultiTracker::KindOfMiss(const Track& t, std::span<const Detection> detections,
                                                const Kept& kept) const {
  const Point3 predicted = Predict(t);
  if (BehindSomeone(detections, predicted)) return MissKind::kBehind;
  if (t.at_side_edge) return MissKind::kOpen;
  for (size_t c = 0; c < kept.count; ++c) {
    if (DistanceFromTrack(predicted, t.position, PositionOf(detections[kept.index[c]])) <= options_.gate_mm) {
      return MissKind::kOpen;
    }
  }
  return MissKind::kVanished;
}

// A user continues on a doubtful detection only when seen (or on one) at most this
// many frames before: a person bending where they stood, not one lost a while (then
// furniture near where they are predicted, with the gate grown, would take them).
constexpr int kDoubtfulMaxUnseen = 3;

// The users the other detections left unpaired and seen lately, paired with doubtful
// detections within gate_mm (AssignGated): per track the doubtful detection's index,
// or -1.
std::array<int, kMaxTrackedUsers> MultiTracker::AssociateDoubtful(
    std::span<const Detection> detections, const std::array<int, kMaxTrackedUsers>& pairs) const {
  std::array<int, kMaxTrackedUsers> out;
  out.fill(-1);
  std::array<size_t, kMaxTrackedUsers> rows{}, cols{};
  size_t n_rows = 0, n_cols = 0;
  for (size_t r = 0; r < tracks_.size(); ++r) {
    const Track& t = tracks_[r];
    if (pairs[r] == kUnassigned && t.id != 0 && t.doubtful_run < options_.doubtful_hold_frames &&
        t.unseen <= kDoubtfulMaxUnseen)
      rows[n_rows++] = r;
  }
  for (size_t i = 0; i < detections.size() && n_cols < kMaxTrackedUsers; ++i)
    if (detections[i].doubtful) cols[n_cols++] = i;
  if (n_rows == 0 || n_cols == 0) return out;
  CostMatrix m;
  m.rows = n_rows;
  m.cols = n_cols;
  for (size_t r = 0; r < n_rows; ++r) {
    const Track& t = tracks_[rows[r]];
    const Point3 predicted = Predict(t);
    for (size_t c = 0; c < n_cols; ++c)
      m.at(r, c) = GatedCost(predicted, t.position, detections[cols[c]], options_.gate_mm);
  }
  const std::array<int, kMaxTrackedUsers> assigned = AssignGated(m, options_.max_gate_mm);
  for (size_t r = 0; r < n_rows; ++r)
    if (assigned[r] != kUnassigned) out[rows[r]] = static_cast<int>(cols[static_cast<size_t>(assigned[r])]);
  return out;
}

void MultiTracker::Step(std::span<const Detection> detections, const Kept& kept, TrackerFrame& out) {
  const std::array<int, kMaxTrackedUsers> pairs = Associate(detections, kept);
  const std::array<int, kMaxTrackedUsers> doubtful = AssociateDoubtful(detections, pairs);
  std::array<bool, kMaxTrackedUsers> taken{};
  size_t alive = 0;  // tracks_[0, alive) are kept, in their order
  for (size_t r = 0; r < tracks_.size(); ++r) {
    Track& t = tracks_[r];
    if (pairs[r] != kUnassigned) {
      const size_t c = static_cast<size_t>(pairs[r]);
      taken[c] = true;
      t.detection = static_cast<int>(kept.index[c]);
      Match(t, detections[kept.index[c]], kept.cut[c]);
    } else if (doubtful[r] >= 0) {
      t.detection = doubtful[r];
      Match(t, detections[static_cast<size_t>(doubtful[r])], IsCut(detections, static_cast<size_t>(doubtful[r])));
    } else if (!Miss(t, KindOfMiss(t, detections, kept), out)) {
      continue;
    }
    tracks_[alive++] = t;
  }
  tracks_.resize(alive);
  for (size_t c = 0; c < kept.count; ++c) {
    if (!taken[c]) StartTrack(detections, kept.index[c], kept.cut[c], out);
  }
}

void MultiTracker::StartTrack(std::span<const Detection> detections, size_t index, bool cut, TrackerFrame& out) {
  if (tracks_.size() >= static_cast<size_t>(options_.max_users)) {
    ++out.dropped;
    return;
  }
  Track t;
  t.key = ++last_key_;
  t.position = PositionOf(detections[index]);
  t.at_side_edge = detections[index].at_side_edge;
  t.anchor = t.position;
  t.anchor_area = AreaOf(detections[index]);
  t.has_anchor = true;
  t.anchor_whole = !cut;
  t.detection = static_cast<int>(index);
  t.seen_run = 1;
  tracks_.push_back(t);
}

void MultiTracker::Report(size_t detections, TrackerFrame& out) const {
  out.track_of.assign(detections, 0);
  for (const Track& t : tracks_) {
    if (t.detection >= 0) out.track_of[static_cast<size_t>(t.detection)] = t.key;
    if (t.id == 0) continue;
    TrackedUser u;
    u.id = t.id;
    u.track = t.key;
    if (t.detection >= 0) u.matched = static_cast<size_t>(t.detection);
    u.position_mm = t.unseen == 0 ? t.position : Add(t.position, Scale(t.velocity, static_cast<float>(t.unseen)));
    u.velocity_mm = t.velocity;
    u.frames_unseen = t.unseen;
    out.users.push_back(u);
  }
  std::sort(out.users.begin(), out.users.end(), [](const TrackedUser& a, const TrackedUser& b) { return a.id < b.id; });
  std::stable_sort(out.events.begin(), out.events.end(), [](const TrackEvent& a, const TrackEvent& b) {
    if (a.kind != b.kind) return a.kind == TrackEventKind::kLeft;
    return a.user_id < b.user_id;
  });
}

Result<TrackerFrame> MultiTracker::Update(std::span<const Detection> detections) {
  DEPTHCAP_RETURN_IF_ERROR(CheckDetections(detections));
  TrackerFrame out;
  const Kept kept = Nearest(detections, static_cast<size_t>(options_.max_users));
  const size_t doubtful = static_cast<size_t>(
      std::count_if(detections.begin(), detections.end(), [](const Detection& d) { return d.doubtful; }));
  out.dropped = detections.size() - doubtful - kept.count;
  Step(detections, kept, out);
  for (Track& t : tracks_) {
    if (t.id == 0 && t.seen_run >= options_.enter_frames && !NearAUser(t)) Announce(t, out);
  }
  Report(detections.size(), out);
  dropped_total_ += out.dropped;
  return out;
}

}  // namespace depthcap
