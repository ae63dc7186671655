#include "lib/pipeline/multi_pipeline.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace depthcap {
namespace {

TrackerOptions TrackerOptionsFor(const PipelineOptions& options, int max_users) {
  TrackerOptions t;
  t.max_users = max_users;
  t.enter_frames = std::max(1, options.enter_frames);
  t.leave_frames = std::max(1, options.leave_frames);
  t.hidden_leave_frames = std::max(t.leave_frames, t.hidden_leave_frames);
  t.vanished_leave_frames = std::clamp(options.vanished_leave_frames, t.leave_frames, t.hidden_leave_frames);
  return t;
}

// Valid options (TrackerOptionsFor keeps them in range): Create cannot refuse them.
MultiTracker MakeTracker(const TrackerOptions& options) { return std::move(MultiTracker::Create(options)).value(); }

// The tracker's view of a person; false when its figures are unusable (the tracker
// would refuse them): such a person is not seen.
bool ToDetection(const PersonStats& s, int image_width, Detection* d) {
  const Point3& c = s.centroid_mm;
  if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || s.median_depth_mm == 0) return false;
  if (s.min_u > s.max_u || s.min_v > s.max_v) return false;
  d->centroid_mm = c;
  d->median_depth_mm = s.median_depth_mm;
  d->box = {s.min_u, s.min_v, s.max_u, s.max_v};
  d->pixel_count = s.pixel_count;
  d->at_side_edge = AtSideEdge(d->box, image_width);
  return true;
}

}  // namespace

FoundPeople FindPeople(const DepthFrame& frame, const SegmenterOptions& options, int max_people) {
  FoundPeople out;
  Result<PeopleSegmentation> found = SegmentPeople(frame, options, std::clamp(max_people, 1, kMaxSegmentPeople));
  if (!found.ok()) return out;  // a malformed frame: nobody in it
  out.dropped = found->dropped;
  for (SegmentedPerson& p : found->people) out.people.push_back({std::move(p.mask), p.stats, false});
  for (SegmentedPerson& p : found->doubtful) out.people.push_back({std::move(p.mask), p.stats, true});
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
      tracker_(MakeTracker(TrackerOptionsFor(options, max_users_))),
      background_(options.background) {}

MultiPipeline::~MultiPipeline() = default;

void MultiPipeline::Reset() {
  tracker_.Reset();
  states_.clear();
}

void MultiPipeline::SetModel(std::shared_ptr<const MatchingModel> model) {
  pending_ = std::move(model);
  has_pending_ = true;
}

void MultiPipeline::ApplyPendingModel() {
  if (!has_pending_) return;
  model_ = std::move(pending_);  // the old one lives on in the users until their matchers are gone
  pending_.reset();
  has_pending_ = false;
  for (auto& [track, state] : states_) state.SetModel(model_);
}

std::vector<Detection> MultiPipeline::Observe(const DepthFrame& frame, std::vector<Seen>* seen, size_t* dropped) {
  FoundPeople found = finder_(frame, options_.segment, max_users_);
  *dropped = found.dropped;
  std::vector<Detection> detections;
  for (size_t i = 0; i < found.people.size(); ++i) {
    FoundPerson& p = found.people[i];
    Detection d;
    if (!ToDetection(p.stats, frame.width, &d)) continue;
    d.doubtful = p.doubtful;
    Seen s;
    s.found = i;
    s.doubtful = s.deferred = p.doubtful;
    s.stats = p.stats;
    if (p.doubtful) {
      s.observation.mask = std::move(p.mask);
    } else if (!ObservePerson(frame, std::move(p.mask), p.stats, model_.get(), options_.skeleton, &s.observation)) {
      continue;
    }
    detections.push_back(d);
    seen->push_back(std::move(s));
  }
  return detections;
}

UserPipeline& MultiPipeline::StateOf(uint64_t track) {
  auto it = states_.find(track);
  if (it == states_.end()) it = states_.emplace(track, UserPipeline(options_, model_)).first;
  return it->second;
}

const PersonObservation* MultiPipeline::ObservationOf(const DepthFrame& frame, size_t i,
                                                      std::vector<Seen>* seen) const {
  Seen& s = (*seen)[i];
  if (s.deferred) {
    s.deferred = false;
    Mask mask = std::move(s.observation.mask);
    s.observation = PersonObservation{};
    s.usable = ObservePerson(frame, std::move(mask), s.stats, model_.get(), options_.skeleton, &s.observation);
  }
  return s.usable ? &s.observation : nullptr;
}

void MultiPipeline::Follow(const DepthFrame& frame, const TrackerFrame& tracked, std::vector<Seen>* seen,
                           MultiOutput* out) {
  std::map<uint64_t, UserPipeline> followed;  // the tracks alive after this frame
  std::vector<bool> user_detection(seen->size(), false);
  for (const TrackedUser& u : tracked.users) {
    UserOutput user;
    user.user_id = u.id;
    user.frame.frame_number = frame.frame_number;
    user.frame.capture_time_us = frame.capture_time_us;
    const PersonObservation* observed = u.matched ? ObservationOf(frame, *u.matched, seen) : nullptr;
    user.frame.person_seen = observed != nullptr;
    user.frame.user_present = true;
    UserPipeline& state = StateOf(u.track);
    state.Update(frame, observed, &user.frame);
    if (observed != nullptr) {
      user_detection[*u.matched] = true;
      user.person = (*seen)[*u.matched].found;
    }
    followed.emplace(u.track, std::move(state));
    out->users.push_back(std::move(user));
  }
  for (size_t i = 0; i < seen->size(); ++i) {
    const uint64_t track = tracked.track_of[i];
    if (track == 0 || user_detection[i] || (*seen)[i].doubtful) continue;  // dropped, a user's (above), doubtful
    PipelineOutput unused;  // a person who is no user yet: followed, not reported
    unused.person_seen = true;
    UserPipeline& state = StateOf(track);
    state.Update(frame, &(*seen)[i].observation, &unused);
    followed.emplace(track, std::move(state));
  }
  states_ = std::move(followed);  // the states of tracks that ended go
}

MultiOutput MultiPipeline::Process(const DepthFrame& camera_frame) {
  ApplyPendingModel();
  const DepthFrame& working = AtWorkingResolution(camera_frame, &working_);
  if (background_.enabled()) background_.Apply(working, &foreground_);
  const DepthFrame& frame = background_.enabled() ? foreground_ : working;
  MultiOutput out;
  out.frame_number = frame.frame_number;
  out.capture_time_us = frame.capture_time_us;
  std::vector<Seen> seen;
  size_t found_dropped = 0;
  const std::vector<Detection> detections = Observe(frame, &seen, &found_dropped);
  out.people_seen = static_cast<size_t>(
      std::count_if(detections.begin(), detections.end(), [](const Detection& d) { return !d.doubtful; }));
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
  }
  Follow(frame, *tracked, &seen, &out);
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
