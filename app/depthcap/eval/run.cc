#include "app/depthcap/eval/run.h"

#include <algorithm>
#include <string>

#include "lib/pose/refine.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

// The sequences of each side and the frame counts of the report's first paragraph.
void Split(const EvalOptions& o, const std::vector<EvalSequence>& sequences, std::vector<const EvalSequence*>* train,
           std::vector<const EvalSequence*>* test, EvalResults* r) {
  for (const EvalSequence& s : sequences) {
    r->frames_read += s.frames_read;
    r->frames_kept += s.frames.size();
    const size_t no_truth = static_cast<size_t>(
        std::count_if(s.frames.begin(), s.frames.end(), [](const EvalFrame& f) { return !HasEveryJoint(f.truth); }));
    r->lost += no_truth;
    if (o.train_subjects.count(s.seq.subject)) {
      train->push_back(&s);
    } else if (o.test_subjects.count(s.seq.subject)) {
      test->push_back(&s);
      r->test_lost += no_truth;
      r->test_read += s.frames_read;
      r->test_kept += s.frames.size();
    }
  }
  r->train_sequences = train->size(), r->test_sequences = test->size();
}

// The feature ablation (each row adds to the one above): the sets without projection
// terms up to the chosen one, then the chosen set with them (when its projection
// weight is > 0); with quick, the chosen features alone.
std::vector<FeatureRun> FeatureRuns(const EvalOptions& o, const std::vector<const EvalSequence*>& train,
                                    const std::vector<const EvalSequence*>& test) {
  const EvalConfig& cfg = o.config;
  std::vector<FeatureRun> runs;
  const bool with_projection = cfg.spec.projection_weight > 0;
  for (int v = 0; v <= static_cast<int>(cfg.spec.set); ++v) {
    const bool last = v == static_cast<int>(cfg.spec.set) && !with_projection;
    if (o.quick && !last) continue;
    FeatureSpec spec = cfg.spec;
    spec.set = static_cast<FeatureSet>(v);
    spec.projection_weight = 0;
    runs.push_back(RunFeatures(spec, cfg, train, test, true));
  }
  if (with_projection) runs.push_back(RunFeatures(cfg.spec, cfg, train, test, true));
  return runs;
}

// Every test sequence streamed by plain DTW over every motion (no shortlist).
std::vector<StreamedSequence> PlainDtwStreams(const EvalConfig& cfg, const MatchSetup& setup,
                                              const std::vector<const EvalSequence*>& test) {
  std::vector<StreamedSequence> streams;
  Progress progress("eval: plain DTW", test.size());
  for (size_t t = 0; t < test.size(); ++t) {
    progress.Update(t, test[t]->seq.name());
    MatcherParams mp = cfg.mp;
    mp.shortlist.max_motions = 0;
    streams.push_back(StreamSequence(*test[t], setup, false, mp, cfg.keep, cfg.keep_near));
  }
  progress.Finish();
  return streams;
}

// How often the shortlist's best motion (and its action) is the plain DTW's.
void CompareStreams(const std::vector<StreamedSequence>& shortlist, const std::vector<StreamedSequence>& plain,
                    const MatchSetup& setup, EvalResults* r) {
  for (size_t t = 0; t < plain.size(); ++t) {
    const StreamedSequence& a = shortlist[t];
    const StreamedSequence& b = plain[t];
    for (size_t i = 0, j = 0; i < a.frames.size() && j < b.frames.size();) {
      if (a.frames[i].index != b.frames[j].index) {
        (a.frames[i].index < b.frames[j].index ? i : j)++;
        continue;
      }
      ++r->stream_frames;
      r->stream_same += a.frames[i].motion == b.frames[j].motion;
      r->stream_same_action += setup.db_action[a.frames[i].motion] == setup.db_action[b.frames[j].motion];
      ++i, ++j;
    }
  }
}

// The whole-sequence action rules: per neighbours value, the shortlist's DTW 1-NN or
// k-NN vote (k 3, 5, 7), and the streaming votes (which do not depend on the
// neighbours: one row); the chosen one has the best train LOSO accuracy.
void ActionRules(const EvalConfig& cfg, const std::vector<ActionResult>& loso, const std::vector<ActionResult>& test,
                 EvalResults* r) {
  const char* const rules[] = {"DTW 1-NN", "DTW 3-NN vote", "DTW 5-NN vote", "DTW 7-NN vote", "streaming votes"};
  auto accuracy = [](const std::vector<ActionResult>& a, size_t n, size_t k) {
    const ActionResult& x = a[n];
    return k == 0 ? x.acc_short() : k == 4 ? x.acc_votes() : x.acc_knn(k - 1);
  };
  for (size_t n = 0; n < std::size(kActionNeighbours); ++n) {
    for (size_t k = 0; k < std::size(rules); ++k) {
      if (k == 4 && n > 0) continue;
      const std::string name = k == 4 ? std::string(rules[4])
                                      : "shortlist (" + std::to_string(cfg.action_sp.max_motions) + " motions, k " +
                                            std::to_string(kActionNeighbours[n]) + ") + " + rules[k];
      r->rules.push_back({name, accuracy(loso, n, k), accuracy(test, n, k)});
    }
  }
  r->rule = 0;  // ties keep the earlier rule
  for (size_t i = 1; i < r->rules.size(); ++i) {
    if (r->rules[i].train_loso > r->rules[r->rule].train_loso) r->rule = i;
  }
}

// Per test subject: the chosen pose, the live skeleton alone, the retrieval floor and
// the legs either way round.
std::vector<SubjectRow> SubjectRows(const EvalOptions& o, const MatchSetup& setup,
                                    const std::vector<const EvalSequence*>& test, const EvalResults& r) {
  std::vector<SubjectRow> rows;
  const VariantRow& fin = r.chosen();
  for (int subject : o.test_subjects) {
    SubjectRow row;
    row.subject = subject;
    std::vector<StreamedSequence> mine;
    for (const StreamedSequence& st : r.main().streams) {
      if (st.seq->seq.subject == subject) mine.push_back(st);
    }
    row.chosen = ScoreVariant(mine, fin.v, r.pose.fusion);
    std::vector<const EvalSequence*> queries;
    for (const EvalSequence* q : test) {
      if (q->seq.subject != subject) continue;
      queries.push_back(q);
      for (const EvalFrame& f : q->frames) {
        if (f.has_live) row.alone.Add(f.live, f.truth);
      }
    }
    row.floor = RetrievalFloor(setup, queries, 4);
    row.either = ScoreLegsEitherWay(mine, fin.v, r.pose.fusion, row.chosen);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

EvalResults Evaluate(const EvalOptions& o, const std::vector<EvalSequence>& sequences) {
  const EvalConfig& cfg = o.config;
  EvalResults r;
  r.options = o;
  std::vector<const EvalSequence*> train, test;
  Split(o, sequences, &train, &test, &r);
  for (const EvalSequence* s : test) {  // the live skeleton alone (baseline 1)
    for (const EvalFrame& f : s->frames) {
      if (f.has_live)
        r.live.Add(f.live, f.truth);
      else
        ++r.live_failed;
    }
  }
  r.runs = FeatureRuns(o, train, test);
  MatchSetup setup;
  BuildSetup(train, cfg.spec, cfg.db_live_skeleton, &setup, cfg.pose());
  setup.steady_height = cfg.steady_height;
  const std::vector<StreamedSequence> plain_dtw =
      o.quick ? std::vector<StreamedSequence>{} : PlainDtwStreams(cfg, setup, test);
  std::vector<ActionResult> loso_actions, test_actions;
  std::vector<StreamedSequence> loso = LeaveOneSubjectOut(train, cfg, &loso_actions);
  AddSilhouetteFits(&loso, cfg.silhouette);
  AddSilhouetteFits(&r.runs.back().streams, cfg.silhouette);
  for (size_t n : kActionNeighbours) {
    ShortlistParams sp = cfg.action_sp;
    sp.neighbours = n;
    test_actions.push_back(RecogniseActions(setup, test, sp, &r.main().streams, false));
  }
  r.pose = PoseAblation(loso, r.main().streams, cfg.silhouette);
  const VariantRow& fin = r.chosen();
  if (!o.quick) r.plain_dtw = ScoreVariant(plain_dtw, fin.v, r.pose.fusion);
  // The recipe the daemon ships for this live skeleton (the constants, rounded) on the
  // same streams, with the live bias the daemon takes from its database's frames where
  // they define the joints otherwise (MatchingModel::live_bias, UserPipeline's recipe).
  PoseRecipe shipped = o.live_skeleton == "morphological" ? LearnedPoseRecipe() : JointModelPoseRecipe();
  LiveOffsets database_bias;
  for (const EvalFrame* f : setup.db_frames) {
    if (f->has_live) database_bias.Add(f->live, f->truth);
  }
  if (database_bias.pairs() > 0) shipped.fusion.live_bias = DatabaseLiveBias(database_bias.Median());
  r.shipped = ScoreVariant(r.main().streams, VariantOf(shipped, "shipped"), shipped.fusion);
  ActionRules(cfg, loso_actions, test_actions, &r);
  if (!o.quick) r.shortlists = ShortlistAblation(train, test, cfg);
  for (const FeatureRun& run : r.runs)
    r.runs_pose.push_back(ScoreVariant(run.streams, r.pose.rows[0].v, r.pose.fusion));
  r.subjects = SubjectRows(o, setup, test, r);
  r.either_all = ScoreLegsEitherWay(r.main().streams, fin.v, r.pose.fusion, fin.test);
  if (!o.quick) CompareStreams(r.main().streams, plain_dtw, setup, &r);
  return r;
}

}  // namespace depthcap::app
