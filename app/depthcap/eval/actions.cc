#include "app/depthcap/eval/actions.h"

#include <algorithm>
#include <chrono>

namespace depthcap::app {
namespace {

// The action most of the k smallest DTW distances among `cands` vote for (each vote
// weighted 1 / rank; ties: the nearer one's).
int KnnAction(const SequenceView& query, const std::vector<SequenceView>& cands, const std::vector<uint32_t>& ids,
              const std::vector<int>& action_of, size_t k) {
  std::vector<std::pair<uint64_t, int>> d;
  for (size_t i = 0; i < cands.size(); ++i) d.push_back({FullDtw(query, cands[i]), action_of[ids[i]]});
  std::sort(d.begin(), d.end());
  std::vector<double> score(21, 0.0);
  int best = 0;
  for (size_t r = 0; r < std::min(k, d.size()); ++r) {
    score[static_cast<size_t>(d[r].second)] += 1.0 / static_cast<double>(r + 1);
    if (score[static_cast<size_t>(d[r].second)] > score[static_cast<size_t>(best)]) best = d[r].second;
  }
  return best;
}

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

ActionResult RecogniseActions(const MatchSetup& setup, const std::vector<const EvalSequence*>& test,
                              const ShortlistParams& sp, const std::vector<StreamedSequence>* streams, bool full,
                              std::vector<size_t>* exhaustive, size_t exact_k) {
  const bool reuse = exhaustive != nullptr && !exhaustive->empty();
  ActionResult res;
  res.confusion.assign(21, std::vector<int>(21, 0));
  std::vector<SequenceView> all;
  for (size_t k = 0; k < setup.db.motions.size(); ++k) all.push_back(setup.db.motion(k));
  DtwWorkspace ws;
  for (size_t t = 0; t < test.size(); ++t) {
    const EvalSequence& q = *test[t];
    if (q.frames.empty()) {
      if (exhaustive != nullptr && !reuse) exhaustive->push_back(all.size());
      continue;
    }
    std::vector<uint16_t> values;
    for (const EvalFrame& f : q.frames) {
      const std::vector<uint16_t> v = LiveFeatures(f, setup.spec);
      values.insert(values.end(), v.begin(), v.end());
    }
    const SequenceView query{values.data(), q.frames.size(), setup.db.dim};
    uint64_t d = 0;
    size_t best = all.size();
    auto t0 = std::chrono::steady_clock::now();
    if (reuse)
      best = (*exhaustive)[t];
    else if (full)
      best = NearestByDtw(query, all, kNoBand, &d, &ws, &res.dtw);
    if (!reuse) res.seconds_full += Since(t0);
    if (exhaustive != nullptr && !reuse) exhaustive->push_back(best);
    t0 = std::chrono::steady_clock::now();
    std::vector<uint32_t> shortlist;
    std::vector<SequenceView> cands;
    int predicted = 0;
    if (sp.max_motions == 0) {
      size_t visited = 0;
      std::vector<MotionDistance> nearest;
      if (sp.neighbours == 0)
        KNearestByExactBound(setup.db, query, exact_k, &nearest, &ws, &visited);
      else
        KNearestByBound(setup.index, setup.db, query, sp.neighbours, exact_k, &nearest, &ws, &visited);
      res.visited += static_cast<long>(visited);
      for (const MotionDistance& m : nearest) shortlist.push_back(m.motion), cands.push_back(all[m.motion]);
      predicted = nearest.empty() ? 0 : setup.db_action[nearest[0].motion];
      res.seconds_short += Since(t0);
    } else {
      Shortlist(setup.index, setup.db, query, sp, &shortlist);
      for (uint32_t k : shortlist) cands.push_back(all[k]);
      const size_t pick = NearestByDtw(query, cands, kNoBand, &d, &ws);
      res.seconds_short += Since(t0);
      res.visited += static_cast<long>(cands.size());
      predicted = pick < cands.size() ? setup.db_action[shortlist[pick]] : 0;
    }
    ++res.queries;
    res.right_full += best < all.size() && setup.db_action[best] == q.seq.action;
    res.right_short += predicted == q.seq.action;
    res.recalled += std::find(shortlist.begin(), shortlist.end(), best) != shortlist.end();
    for (size_t i = 0; i < res.right_knn.size(); ++i) {
      res.right_knn[i] += KnnAction(query, cands, shortlist, setup.db_action, 3 + 2 * i) == q.seq.action;
    }
    if (streams) res.right_votes += (*streams)[t].voted_action == q.seq.action;
    ++res.confusion[static_cast<size_t>(q.seq.action)][static_cast<size_t>(predicted)];
  }
  return res;
}

}  // namespace depthcap::app
