#include "app/depthcap/eval/setup.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <thread>

#include "lib/pose/retarget.h"

namespace depthcap::app {
namespace {

// A database frame's live skeleton of enrollment placed like its output skeleton
// (confidences 0 when it has none).
Skeleton EnrolledLive(const EvalFrame& db, const PersonAnchor& from, const PersonAnchor& to) {
  if (db.has_live) return Retarget(db.live, from, to, kEvalK);
  Skeleton none;
  for (JointState& j : none.joints) j.confidence = 0;
  return none;
}

}  // namespace

void AddSilhouetteFits(std::vector<StreamedSequence>* streams, const SilhouetteParams& params) {
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t i = next++; i < streams->size(); i = next++) {
      for (StreamedFrame& f : (*streams)[i].frames) {
        f.top_fit.clear(), f.near_fit.clear();
        for (const Skeleton& s : f.top) f.top_fit.push_back(FitSilhouette(s, f.frame->view, kEvalK, params));
        for (const Skeleton& s : f.near) f.near_fit.push_back(FitSilhouette(s, f.frame->view, kEvalK, params));
      }
    }
  };
  std::thread other(worker);
  worker();
  other.join();
}

std::vector<uint16_t> LiveFeatures(const EvalFrame& f, const FeatureSpec& spec) {
  const std::vector<uint16_t>* fd = spec.set == FeatureSet::kPaper ? &f.fd_paper : &f.fd_both;
  return FrameFeatures({fd, f.stats, f.has_live ? &f.live : nullptr, &f.fd_proj}, spec);
}

namespace {

// The frames of `s` a database holds: those whose truth has every joint, as
// enrollment keeps them (lib/enroll/enroll.h: a lost tracker gives no pose).
std::vector<const EvalFrame*> EnrolledFrames(const EvalSequence& s) {
  std::vector<const EvalFrame*> out;
  for (const EvalFrame& f : s.frames) {
    if (HasEveryJoint(f.truth)) out.push_back(&f);
  }
  return out;
}

// The feature database of `train` for `spec`.
FeatureDatabase DatabaseOf(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec,
                           bool db_live_skeleton) {
  FeatureDatabase db;
  db.dim = FeatureDim(spec, 16);
  for (const EvalSequence* s : train) {
    const std::vector<const EvalFrame*> frames = EnrolledFrames(*s);
    if (frames.empty()) continue;
    std::vector<uint16_t> values;
    for (const EvalFrame* f : frames) {
      const std::vector<uint16_t>* fd = spec.set == FeatureSet::kPaper ? &f->fd_paper : &f->fd_both;
      const Skeleton* sk = db_live_skeleton ? (f->has_live ? &f->live : nullptr) : &f->truth;
      const std::vector<uint16_t> v = FrameFeatures({fd, f->stats, sk, &f->fd_proj}, spec);
      values.insert(values.end(), v.begin(), v.end());
    }
    db.AddMotion(values, frames.size());
  }
  return db;
}

}  // namespace

void BuildSetup(const std::vector<const EvalSequence*>& train, const FeatureSpec& spec, bool db_live_skeleton,
                MatchSetup* out, const FeatureSpec* pose_spec) {
  out->spec = spec;
  out->db_live_skeleton = db_live_skeleton;
  out->db = DatabaseOf(train, spec, db_live_skeleton);
  for (const EvalSequence* s : train) {
    const std::vector<const EvalFrame*> frames = EnrolledFrames(*s);
    if (frames.empty()) continue;
    out->db_frames.insert(out->db_frames.end(), frames.begin(), frames.end());
    std::vector<float> heights;
    for (const EvalFrame* f : frames) heights.push_back(AnchorOf(f->stats, spec.fy).height_mm);
    std::nth_element(heights.begin(), heights.begin() + static_cast<long>(heights.size() / 2), heights.end());
    out->db_height.insert(out->db_height.end(), frames.size(), heights[heights.size() / 2]);
    out->db_action.push_back(s->seq.action);
  }
  out->index.Build(out->db.values.data(), out->db.frame_count(), out->db.dim);
  out->separate_pose = pose_spec != nullptr;
  if (pose_spec) {
    out->pose_spec = *pose_spec;
    out->pose_db = DatabaseOf(train, *pose_spec, db_live_skeleton);
    out->pose_index.Build(out->pose_db.values.data(), out->pose_db.frame_count(), out->pose_db.dim);
  }
}

StreamedSequence StreamSequence(const EvalSequence& test, const MatchSetup& setup, bool use_index,
                                const MatcherParams& mp, size_t keep, size_t keep_near) {
  StreamedSequence out;
  out.seq = &test;
  StreamingMatcher matcher(&setup.db, use_index ? &setup.index : nullptr, mp);
  const double fy = setup.spec.fy;
  std::map<int, int> votes;
  std::vector<float> heights;  // the live person's so far (causal)
  for (const EvalFrame& f : test.frames) {
    PersonAnchor live = AnchorOf(f.stats, fy);
    heights.push_back(live.height_mm);
    if (setup.steady_height) {
      std::vector<float> h(heights.end() - static_cast<long>(std::min<size_t>(heights.size(), 45)), heights.end());
      std::nth_element(h.begin(), h.begin() + static_cast<long>(h.size() / 2), h.end());
      live.height_mm = h[h.size() / 2];
    }
    auto anchor_of = [&](size_t db_frame) {
      PersonAnchor a = AnchorOf(setup.db_frames[db_frame]->stats, fy);
      if (setup.steady_height) a.height_mm = setup.db_height[db_frame];
      return a;
    };
    const std::vector<uint16_t> v = LiveFeatures(f, setup.spec);
    const MatchResult r = matcher.Push(v.data());
    if (!r.matched) continue;
    StreamedFrame sf;
    sf.frame = &f;
    sf.motion = r.motion;
    sf.action = setup.db_action[r.motion];
    sf.index = static_cast<size_t>(&f - test.frames.data());
    for (const MatchResult& c : matcher.ranked()) {
      if (sf.top.size() >= keep) break;
      const size_t at = setup.db.motions[c.motion].first + c.frame;
      sf.top.push_back(Retarget(setup.db_frames[at]->truth, anchor_of(at), live, kEvalK));
      sf.cost.push_back(c.cost);
      sf.top_action.push_back(setup.db_action[c.motion]);
      sf.top_live.push_back(EnrolledLive(*setup.db_frames[at], anchor_of(at), live));
    }
    std::vector<uint32_t> found(keep_near);
    std::vector<uint64_t> dist(keep_near);
    const std::vector<uint16_t> pv = setup.separate_pose ? LiveFeatures(f, setup.pose_spec) : std::vector<uint16_t>{};
    const size_t got = setup.separate_pose ? setup.pose_index.Knn(pv.data(), keep_near, found.data(), dist.data())
                                           : setup.index.Knn(v.data(), keep_near, found.data(), dist.data());
    for (size_t i = 0; i < got; ++i) {
      sf.near.push_back(Retarget(setup.db_frames[found[i]]->truth, anchor_of(found[i]), live, kEvalK));
      sf.near_dist.push_back(dist[i]);
      sf.near_action.push_back(setup.db_action[setup.db.motion_of[found[i]]]);
      sf.near_live.push_back(EnrolledLive(*setup.db_frames[found[i]], anchor_of(found[i]), live));
    }
    ++votes[setup.db_action[r.motion]];
    out.frames.push_back(std::move(sf));
  }
  int best = 0;
  for (const auto& [action, n] : votes) {
    if (n > best) best = n, out.voted_action = action;
  }
  return out;
}

namespace {

// f's pools cut to `action`'s candidates (unchanged when none is of it).
void CutToAction(int action, StreamedFrame* f) {
  StreamedFrame cut = *f;
  cut.top.clear(), cut.cost.clear(), cut.top_action.clear(), cut.top_live.clear(), cut.top_fit.clear();
  cut.near.clear(), cut.near_dist.clear(), cut.near_action.clear(), cut.near_live.clear(), cut.near_fit.clear();
  const bool top_fits = f->top_fit.size() == f->top.size(), near_fits = f->near_fit.size() == f->near.size();
  for (size_t i = 0; i < f->top.size(); ++i) {
    if (f->top_action[i] != action) continue;
    cut.top.push_back(f->top[i]), cut.cost.push_back(f->cost[i]), cut.top_action.push_back(action);
    cut.top_live.push_back(f->top_live[i]);
    if (top_fits) cut.top_fit.push_back(f->top_fit[i]);
  }
  for (size_t i = 0; i < f->near.size(); ++i) {
    if (f->near_action[i] != action) continue;
    cut.near.push_back(f->near[i]), cut.near_dist.push_back(f->near_dist[i]), cut.near_action.push_back(action);
    cut.near_live.push_back(f->near_live[i]);
    if (near_fits) cut.near_fit.push_back(f->near_fit[i]);
  }
  if (cut.top.empty() && cut.near.empty()) return;
  if (cut.top.empty()) {
    cut.top = f->top, cut.cost = f->cost, cut.top_action = f->top_action, cut.top_live = f->top_live;
    cut.top_fit = f->top_fit;
  }
  *f = std::move(cut);
}

}  // namespace

std::vector<StreamedSequence> PoolWithinAction(const std::vector<StreamedSequence>& streams, size_t window) {
  std::vector<StreamedSequence> out = streams;
  for (StreamedSequence& s : out) {
    std::map<int, size_t> votes;
    for (size_t i = 0; i < s.frames.size(); ++i) {
      ++votes[s.frames[i].action];
      if (i >= window) --votes[s.frames[i - window].action];
      int voted = s.frames[i].action;
      size_t most = votes[voted];
      for (const auto& [action, n] : votes) {
        if (n > most) most = n, voted = action;
      }
      CutToAction(voted, &s.frames[i]);
    }
  }
  return out;
}

}  // namespace depthcap::app
