#include "app/depthcap/eval/experiments.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "lib/pose/retarget.h"
#include "platform/term/progress.h"

namespace depthcap::app {

FeatureRun RunFeatures(const FeatureSpec& spec, const EvalConfig& cfg, const std::vector<const EvalSequence*>& train,
                       const std::vector<const EvalSequence*>& test, bool full) {
  FeatureRun run;
  run.name = FeatureSetName(spec.set);
  if (spec.projection_weight > 0) {
    char weight[32];
    std::snprintf(weight, sizeof weight, "%g", spec.projection_weight);
    run.name = std::string("+ side/top projection descriptors (weight ") + weight + ")";
  }
  MatchSetup setup;
  BuildSetup(train, spec, cfg.db_live_skeleton, &setup, spec.set == cfg.spec.set ? cfg.pose() : nullptr);
  setup.steady_height = cfg.steady_height;
  Progress progress(std::string("eval: ") + run.name, test.size());
  for (size_t t = 0; t < test.size(); ++t) {
    progress.Update(t, test[t]->seq.name());
    run.streams.push_back(StreamSequence(*test[t], setup, true, cfg.mp, cfg.keep, cfg.keep_near));
  }
  progress.Finish();
  run.actions = RecogniseActions(setup, test, cfg.action_sp, &run.streams, full);
  return run;
}

namespace {

void AddActions(const ActionResult& a, ActionResult* total) {
  total->queries += a.queries, total->right_short += a.right_short, total->right_votes += a.right_votes;
  for (size_t i = 0; i < a.right_knn.size(); ++i) total->right_knn[i] += a.right_knn[i];
}

}  // namespace

std::vector<StreamedSequence> LeaveOneSubjectOut(const std::vector<const EvalSequence*>& train, const EvalConfig& cfg,
                                                 std::vector<ActionResult>* actions) {
  std::set<int> subjects;
  for (const EvalSequence* s : train) subjects.insert(s->seq.subject);
  std::vector<StreamedSequence> out;
  actions->assign(std::size(kActionNeighbours), ActionResult{});
  for (int held : subjects) {
    std::vector<const EvalSequence*> db, queries;
    for (const EvalSequence* s : train) (s->seq.subject == held ? queries : db).push_back(s);
    MatchSetup setup;
    BuildSetup(db, cfg.spec, cfg.db_live_skeleton, &setup, cfg.pose());
    setup.steady_height = cfg.steady_height;
    std::vector<StreamedSequence> streams;
    for (const EvalSequence* q : queries)
      streams.push_back(StreamSequence(*q, setup, true, cfg.mp, cfg.keep, cfg.keep_near));
    for (size_t n = 0; n < std::size(kActionNeighbours); ++n) {
      ShortlistParams sp = cfg.action_sp;
      sp.neighbours = kActionNeighbours[n];
      AddActions(RecogniseActions(setup, queries, sp, &streams, false), &(*actions)[n]);
    }
    out.insert(out.end(), streams.begin(), streams.end());
  }
  return out;
}

Floor RetrievalFloor(const MatchSetup& setup, const std::vector<const EvalSequence*>& queries, size_t step) {
  constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);
  auto relative = [](const Skeleton& s, std::vector<Point3>* out) {
    for (size_t j = 0; j < kJointCount; ++j) {
      if (j == kRoot) continue;
      const Point3 a = s.joints[j].position, r = s.joints[kRoot].position;
      out->push_back({a.x - r.x, a.y - r.y, a.z - r.z});
    }
  };
  std::vector<Point3> db;  // per database frame, its 14 root-relative joints
  std::vector<float> db_height;
  for (const EvalFrame* f : setup.db_frames) {
    relative(f->truth, &db);
    db_height.push_back(AnchorOf(f->stats, setup.spec.fy).height_mm);
  }
  const size_t n = kJointCount - 1;
  double sum = 0;
  long frames = 0, right = 0;
  for (const EvalSequence* q : queries) {
    for (size_t i = 0; i < q->frames.size(); i += step) {
      const EvalFrame& f = q->frames[i];
      if (!HasEveryJoint(f.truth)) continue;  // the tracker lost the person: no truth
      std::vector<Point3> truth;
      relative(f.truth, &truth);
      const float live_h = AnchorOf(f.stats, setup.spec.fy).height_mm;
      double best = 1e30;
      for (size_t d = 0; d < db_height.size(); ++d) {
        const float s = db_height[d] > 0 && live_h > 0 ? std::clamp(live_h / db_height[d], 0.8f, 1.25f) : 1.0f;
        double e = 0;
        for (size_t j = 0; j < n && e < best * static_cast<double>(n); ++j) {
          const Point3& a = db[d * n + j];
          const double dx = s * a.x - truth[j].x, dy = s * a.y - truth[j].y, dz = s * a.z - truth[j].z;
          e += std::sqrt(dx * dx + dy * dy + dz * dz);
        }
        best = std::min(best, e / static_cast<double>(n));
      }
      sum += best;
      right += best <= 150.0;
      ++frames;
    }
  }
  return frames ? Floor{sum / static_cast<double>(frames),
                        100.0 * static_cast<double>(right) / static_cast<double>(frames)}
                : Floor{};
}

namespace {

// The truth with its knees and feet swapped left for right (MSR Action3D's tracker
// crosses them: in s02 the left knee and foot lie right of the right ones while the
// hips and shoulders do not in 56% of frames, in the other subjects 0-3%).
Skeleton LegsSwapped(const Skeleton& s) {
  Skeleton out = s;
  std::swap(out[Joint::kLeftKnee], out[Joint::kRightKnee]);
  std::swap(out[Joint::kLeftFoot], out[Joint::kRightFoot]);
  return out;
}

}  // namespace

PoseTally ScoreLegsEitherWay(const std::vector<StreamedSequence>& streams, const PoseVariant& v,
                             const JointFusion& fusion, const PoseTally& as_is) {
  std::vector<StreamedSequence> a = streams;
  std::vector<EvalFrame> swapped_frames;
  size_t n = 0;
  for (const StreamedSequence& s : streams) n += s.frames.size();
  swapped_frames.reserve(n);
  for (StreamedSequence& s : a) {
    for (StreamedFrame& f : s.frames) {
      swapped_frames.push_back(*f.frame);
      swapped_frames.back().truth = LegsSwapped(f.frame->truth);
    }
  }
  size_t k = 0;
  for (StreamedSequence& s : a) {
    for (StreamedFrame& f : s.frames) f.frame = &swapped_frames[k++];
  }
  const PoseTally other = ScoreVariant(a, v, fusion);
  PoseTally best;  // per frame the smaller error; only the frame-level figures
  for (size_t i = 0; i < as_is.frame_errors.size(); ++i) {
    const float e = std::min(as_is.frame_errors[i], other.frame_errors[i]);
    best.frame_errors.push_back(e);
    best.root_sum += e;
    best.right += e <= 150.0f;
    ++best.frames;
  }
  return best;
}

std::vector<ShortlistRow> ShortlistAblation(const std::vector<const EvalSequence*>& train,
                                            const std::vector<const EvalSequence*>& test, const EvalConfig& cfg) {
  MatchSetup setup;
  BuildSetup(train, cfg.spec, cfg.db_live_skeleton, &setup);
  setup.steady_height = cfg.steady_height;
  const ShortlistRanking V = ShortlistRanking::kVotes, B = ShortlistRanking::kNearestBound;
  std::vector<ShortlistRow> rows{
      {"votes, k 8, 16 motions (before)", {8, 16, V}, {}},
      {"votes, k 64, 16 motions", {64, 16, V}, {}},
      {"nearest bound, k 8, 16 motions", {8, 16, B}, {}},
      {"nearest bound, k 32, 16 motions", {32, 16, B}, {}},
      {"nearest bound, k 64, 16 motions", {64, 16, B}, {}},
      {"nearest bound, k 64, 32 motions", {64, 32, B}, {}},
      {"nearest bound, k 64, 64 motions", {64, 64, B}, {}},
      {"nearest-bound-ordered search, k 64 (stops at bound >= 7th best)", {64, 0, B}, {}},
      {"nearest-bound-ordered search, k 16 / 1-NN (stops at bound >= best)", {16, 0, B}, {}, 1},
      {"nearest-bound-ordered search, k 32 / 1-NN (stops at bound >= best)", {32, 0, B}, {}, 1},
      {"nearest-bound-ordered search, k 64 / 1-NN (stops at bound >= best)", {64, 0, B}, {}, 1},
      {"exact row/column-bound search (no index; stops at bound >= 7th best)", {0, 0, B}, {}},
      {"exact row/column-bound search (no index; 1-NN, stops at bound >= best)", {0, 0, B}, {}, 1}};
  Progress progress("eval: shortlists", rows.size());
  std::vector<size_t> exhaustive;  // computed (and timed) once, for the first row
  for (size_t i = 0; i < rows.size(); ++i) {
    progress.Update(i, rows[i].name);
    rows[i].r = RecogniseActions(setup, test, rows[i].sp, nullptr, true, &exhaustive, rows[i].exact_k);
  }
  for (size_t i = 1; i < rows.size(); ++i) rows[i].r.seconds_full = rows[0].r.seconds_full;
  progress.Finish();
  return rows;
}

}  // namespace depthcap::app
