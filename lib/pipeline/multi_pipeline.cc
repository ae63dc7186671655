#include "lib/pipeline/multi_pipeline.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace depthcap {
namespace {

TrackerOptions TrackerOptionsFor(const PipelineOptions& options, int max_users) {
  TrackerOptions t;
  t.max_users = max_users;
  t.enter_frames = std::max(1, options.enter_frames);
  t.leave_frames = std::max(1, options.leave_frames);
  t.hidden_leave_frames = std::max(t.leave_frames, t.hidden_leave_frames);
  return t;
}

// Valid options (TrackerOptionsFor keeps them in range): Create cannot refuse them.
MultiTracker MakeTracker(const TrackerOptions& options) { return std::move(MultiTracker::Create(options)).value(); }

// The tracker's view of a person; false when its figures are unusable (the tracker
// would refuse them): such a person is not seen.
bool ToDetection(const PersonStats& s, Detection* d) {
  const Point3& c = s.centroid_mm;
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || s.median_depth_mm == 0) return false;
  if (s.min_u > s.max_u || s.min_v > s.max_v) return false;
  d->centroid_mm = c;
  d->median_depth_mm = s.median_depth_mm;
  d->box = {s.min_u, s.min_v, s.max_u, s.max_v};
  d->pixel_count = s.pixel_count;
  return true;
}

// The tracker's position of a detection: centroid x, y and median depth, mm.
Point3 PositionOf(const Detection& d) {
  return {d.centroid_mm.x, d.centroid_mm.y, static_cast<float>(d.median_depth_mm)};
}

double Distance(const Point3& a, const Point3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

}  // namespace

FoundPeople FindPeople(const DepthFrame& frame, const SegmenterOptions& options, int max_people) {
  FoundPeople out;
  Result<PeopleSegmentation> found = SegmentPeople(frame, options, std::clamp(max_people, 1, kMaxSegmentPeople));
  if (!found.ok()) return out;  // a malformed frame: nobody in it
  out.dropped = found->dropped;
  for (SegmentedPerson& p : found->people) out.people.push_back({std::move(p.mask), p.stats});
  return out;
}

size_t MultiOutput::present_users() const {
  return static_cast<size_t>(
      std::count_if(users.begin(), users.end(), [](const UserOutput& u) { return u.frame.user_present; }));
}

MultiPipeline::MultiPipeline(const PipelineOptions& options, int max_users, std::shared_ptr<const MatchingModel> model,
                             PeopleFinder finder)
    : options_(options),
      max_users_(std::clamp(max_users, 1, kMaxTrackedUsers)),
      finder_(std::move(finder)),
      model_(std::move(model)),
      tracker_(MakeTracker(TrackerOptionsFor(options, max_users_))) {}

MultiPipeline::~MultiPipeline() = default;

void MultiPipeline::SetModel(std::shared_ptr<const MatchingModel> model) {
  pending_ = std::move(model);
  has_pending_ = true;
}

void MultiPipeline::ApplyPendingModel() {
  if (!has_pending_) return;
  model_ = std::move(pending_);  // the old one lives on in the users until their matchers are gone
  pending_.reset();
  has_pending_ = false;
  for (auto& [id, user] : users_) user.SetModel(model_);
  for (Candidate& c : candidates_) c.state.SetModel(model_);
}

std::vector<Detection> MultiPipeline::Observe(const DepthFrame& frame, std::vector<PersonObservation>* seen,
                                              size_t* dropped) {
  FoundPeople found = finder_(frame, options_.segment, max_users_);
  *dropped = found.dropped;
  std::vector<Detection> detections;
  for (FoundPerson& p : found.people) {
    Detection d;
    PersonObservation o;
    if (!ToDetection(p.stats, &d)) continue;
    if (!ObservePerson(frame, std::move(p.mask), p.stats, model_.get(), options_.skeleton, &o)) continue;
    detections.push_back(d);
    seen->push_back(std::move(o));
  }
  return detections;
}

std::vector<int> MultiPipeline::PairCandidates(const std::vector<Detection>& detections,
                                               const std::vector<size_t>& open) const {
  // Every pair within the gate, nearest first (ties: detection, then candidate order).
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t i = 0; i < open.size(); ++i) {
    for (size_t c = 0; c < candidates_.size(); ++c) {
      const double d = Distance(PositionOf(detections[open[i]]), candidates_[c].position);
      if (d <= tracker_.options().gate_mm) pairs.emplace_back(d, i, c);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int> out(open.size(), -1);
  std::vector<bool> taken(candidates_.size(), false);
  for (const auto& [d, i, c] : pairs) {
    if (out[i] >= 0 || taken[c]) continue;
    out[i] = static_cast<int>(c);
    taken[c] = true;
  }
  return out;
}

void MultiPipeline::Follow(const DepthFrame& frame, const TrackerFrame& tracked,
                           const std::vector<Detection>& detections, const std::vector<PersonObservation>& seen,
                           MultiOutput* out) {
  // The detections of users announced before this frame are theirs; the others
  // continue last frame's candidates (the users announced now among them).
  std::vector<int> entered_by(detections.size(), 0);  // the id announced with the detection, 0 = none
  std::vector<bool> claimed(detections.size(), false);
  for (const TrackedUser& u : tracked.users) {
    if (!u.matched) continue;
    if (users_.count(u.id)) {
      claimed[*u.matched] = true;
    } else {
      entered_by[*u.matched] = u.id;
    }
  }
  std::vector<size_t> open;
  for (size_t i = 0; i < detections.size(); ++i) {
    if (!claimed[i]) open.push_back(i);
  }
  const std::vector<int> pair = PairCandidates(detections, open);
  std::vector<Candidate> next;
  for (size_t k = 0; k < open.size(); ++k) {
    const size_t i = open[k];
    UserPipeline state =
        pair[k] >= 0 ? std::move(candidates_[static_cast<size_t>(pair[k])].state) : UserPipeline(options_, model_);
    if (entered_by[i] > 0) {
      users_.emplace(entered_by[i], std::move(state));
      continue;
    }
    PipelineOutput unused;  // a person who is no user: followed, not reported
    unused.person_seen = true;
    state.Update(frame, &seen[i], &unused);
    next.push_back({PositionOf(detections[i]), std::move(state)});
  }
  candidates_ = std::move(next);
  for (const TrackedUser& u : tracked.users) {
    UserOutput user;
    user.user_id = u.id;
    user.frame.frame_number = frame.frame_number;
    user.frame.capture_time_us = frame.capture_time_us;
    user.frame.person_seen = u.matched.has_value();
    user.frame.user_present = true;
    users_.at(u.id).Update(frame, u.matched ? &seen[*u.matched] : nullptr, &user.frame);
    out->users.push_back(std::move(user));
  }
}

MultiOutput MultiPipeline::Process(const DepthFrame& frame) {
  ApplyPendingModel();
  MultiOutput out;
  out.frame_number = frame.frame_number;
  out.capture_time_us = frame.capture_time_us;
  std::vector<PersonObservation> seen;
  size_t found_dropped = 0;
  const std::vector<Detection> detections = Observe(frame, &seen, &found_dropped);
  out.people_seen = detections.size();
  Result<TrackerFrame> tracked = tracker_.Update(detections);
  if (!tracked.ok()) tracked = tracker_.Update({});  // not reached: ToDetection keeps what the tracker takes
  for (const TrackEvent& e : tracked->events) {
    if (e.kind != TrackEventKind::kLeft) continue;
    UserOutput left;
    left.user_id = e.user_id;
    left.frame.frame_number = frame.frame_number;
    left.frame.capture_time_us = frame.capture_time_us;
    left.frame.change = PresenceChange::kLeft;
    out.users.push_back(std::move(left));
    users_.erase(e.user_id);
  }
  Follow(frame, *tracked, detections, seen, &out);
  for (const TrackEvent& e : tracked->events) {
    if (e.kind != TrackEventKind::kEntered) continue;
    for (UserOutput& u : out.users) {
      if (u.user_id == e.user_id && u.frame.user_present) u.frame.change = PresenceChange::kEntered;
    }
  }
  std::sort(out.users.begin(), out.users.end(),
            [](const UserOutput& a, const UserOutput& b) { return a.user_id < b.user_id; });
  out.dropped = found_dropped + tracked->dropped;
  dropped_total_ += out.dropped;
  return out;
}

}  // namespace depthcap
