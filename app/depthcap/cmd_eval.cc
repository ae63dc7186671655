// depthcap eval: the whole matching pipeline on MSR Action3D, cross-subject
// (app/depthcap/eval/run.h): the flags, the sequences, the report. Writes
// OUTDIR/report.md and PNG plots; docs/accuracy.md explains the tables. With
// --joint-model FILE (depthcap train-pose) the live skeleton everywhere (the live
// frames' and the database frames' features, the fusion, the row alone) is the
// learned estimator's, as in a database created with that model; --cross-fit-models
// PATTERN (e.g. without-s%d.model) gives each train subject's frames the live skeleton
// of a model trained without that subject, so that the database and the choices made
// on the train subjects see the estimator as it sees a new person (as on an appliance
// whose model never saw the people it enrolled).
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/eval/load.h"
#include "app/depthcap/eval/report.h"
#include "app/depthcap/eval/run.h"
#include "lib/forest/model_bytes.h"
#include "lib/io/file_bytes.h"
#include "lib/io/msr_action3d.h"
#include "lib/store/load.h"

namespace depthcap::app {
namespace {

// The feature terms of matching and of a separate pose index (--pose-*: given, the
// nearest frames for the pose come from features of their own).
void ParseFeatures(ArgParser* p, EvalConfig* cfg) {
  const std::string descriptor = p->Option("--descriptor", "body");
  const char* const sets[] = {"paper", "both", "shape", "depth", "body"};
  const auto set_it = std::find(std::begin(sets), std::end(sets), descriptor);
  if (set_it == std::end(sets)) p->Error("--descriptor: paper, both, shape, depth or body");
  cfg->spec.set = static_cast<FeatureSet>(set_it - std::begin(sets));
  cfg->spec.weight = p->DoubleOption("--feature-weight", cfg->spec.weight);
  cfg->spec.body_weight = p->DoubleOption("--body-weight", cfg->spec.body_weight);
  cfg->spec.projection_weight = p->DoubleOption("--projection-weight", cfg->spec.projection_weight);
  if (p->Has("--pose-weight") || p->Has("--pose-body-weight") || p->Has("--pose-projection-weight")) {
    FeatureSpec pose = cfg->spec;
    pose.weight = p->DoubleOption("--pose-weight", cfg->spec.weight);
    pose.body_weight = p->DoubleOption("--pose-body-weight", cfg->spec.body_weight);
    pose.projection_weight = p->DoubleOption("--pose-projection-weight", cfg->spec.projection_weight);
    cfg->pose_spec = pose;
  }
}

// The matcher, whole-sequence recognition and the pose's silhouette parameters.
void ParseMatching(ArgParser* p, EvalConfig* cfg) {
  cfg->mp.window = static_cast<size_t>(p->IntOption("--window", static_cast<long>(cfg->mp.window), 1, INT_MAX));
  cfg->mp.shortlist.max_motions = static_cast<size_t>(p->IntOption("--shortlist", 16, 1, INT_MAX));
  cfg->mp.shortlist.neighbours = static_cast<size_t>(p->IntOption("--neighbours", 64, 1, INT_MAX));
  cfg->action_sp = cfg->mp.shortlist;
  cfg->action_sp.max_motions = static_cast<size_t>(p->IntOption("--action-shortlist", 16, 1, INT_MAX));
  const std::string ranking = p->Option("--ranking", "bound");
  if (ranking != "votes" && ranking != "bound") p->Error("--ranking: votes or bound");
  cfg->mp.shortlist.ranking = ranking == "votes" ? ShortlistRanking::kVotes : ShortlistRanking::kNearestBound;
  cfg->action_sp.ranking = cfg->mp.shortlist.ranking;
  const std::string db_skeleton = p->Option("--db-skeleton", "live");
  if (db_skeleton != "stored" && db_skeleton != "live") p->Error("--db-skeleton: stored or live");
  cfg->db_live_skeleton = db_skeleton == "live";
  cfg->steady_height = p->Option("--scale", "frame") == "steady";
  // The candidates' fits are computed once with these and serve every variant.
  SilhouetteParams& sil = cfg->silhouette;
  sil.front_tolerance_mm = static_cast<float>(p->DoubleOption("--silhouette-front", sil.front_tolerance_mm));
  sil.cover_radius_mm = static_cast<float>(p->DoubleOption("--silhouette-cover", sil.cover_radius_mm));
  sil.cap_mm = static_cast<float>(p->DoubleOption("--silhouette-cap", sil.cap_mm));
  sil.lower_legs = p->IntOption("--silhouette-feet", sil.lower_legs ? 1 : 0, 0, 1) != 0;
}

// A joint model file (depthcap train-pose) and its SHA-256 (the eval cache's key).
struct JointModelFile {
  forest::Forest forest;
  std::string sha256;
};

Result<JointModelFile> ReadJointModelFile(const std::string& path) {
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  Result<forest::Forest> parsed = forest::ParseForest(*bytes);
  if (!parsed.ok()) return parsed.status().WithContext(path);
  return JointModelFile{std::move(*parsed), JointModelSha256(*bytes)};
}

// The dataset's sequences of both sides; with limit > 0 every n-th of them, so both
// sides keep sequences.
Result<std::vector<MsrSequence>> ChosenSequences(const std::string& data, const EvalOptions& o, long limit) {
  std::set<int> both_sides = o.train_subjects;
  both_sides.insert(o.test_subjects.begin(), o.test_subjects.end());
  Result<std::vector<MsrSequence>> listed = ListMsrSequences(data, both_sides);
  if (!listed.ok() || limit <= 0 || listed->size() <= static_cast<size_t>(limit)) return listed;
  std::vector<MsrSequence> thin;
  for (size_t i = 0; i < listed->size(); i += listed->size() / static_cast<size_t>(limit) + 1)
    thin.push_back((*listed)[i]);
  return thin;
}

int RunEval(const std::vector<std::string>& args) {
  ArgParser p("eval", args);
  const std::string data = p.Option("--data", "");
  const std::string report = p.Option("--report", "");
  EvalOptions o;
  o.config = DefaultEvalConfig();
  const std::string train_text = p.Option("--train-subjects", "1,3,5,7");
  const std::string test_text = p.Option("--test-subjects", "2,4,6,8");
  o.train_subjects.clear(), o.test_subjects.clear();
  if (!ParseNumberList(train_text, 1, 99, &o.train_subjects) || !ParseNumberList(test_text, 1, 99, &o.test_subjects)) {
    p.Error("subjects: expected numbers like 1,3,5");
  }
  ParseFeatures(&p, &o.config);
  ParseMatching(&p, &o.config);
  const long limit = p.IntOption("--limit", 0, 0, INT_MAX);
  const std::string cache = p.Option("--cache", "");
  const std::string joint_model_path = p.Option("--joint-model", "");
  const std::string cross_fit_pattern = p.Option("--cross-fit-models", "");
  o.quick = p.Flag("--quick");
  if (data.empty() || report.empty()) p.Error("--data DIR and --report OUTDIR are required");
  if (o.train_subjects.empty() || o.test_subjects.empty())
    p.Error("--train-subjects and --test-subjects need a subject each at least");
  if (!cross_fit_pattern.empty() && (joint_model_path.empty() || cross_fit_pattern.find("%d") == std::string::npos))
    p.Error("--cross-fit-models PATTERN needs --joint-model and a %d in PATTERN for the subject left out");
  if (!p.Finish(0, 0)) return 2;
  const Result<std::vector<MsrSequence>> seqs = ChosenSequences(data, o, limit);
  if (!seqs.ok()) {
    std::fprintf(stderr, "depthcap eval: %s\n", seqs.status().ToString().c_str());
    return 1;
  }
  std::optional<JointModelFile> joint_model;
  std::map<int, JointModelFile> without;  // --cross-fit-models: per train subject
  if (!joint_model_path.empty()) {
    Result<JointModelFile> model = ReadJointModelFile(joint_model_path);
    if (!model.ok()) {
      std::fprintf(stderr, "depthcap eval: %s\n", model.status().ToString().c_str());
      return 1;
    }
    joint_model = std::move(*model);
    o.live_skeleton = "joint model " + joint_model->sha256.substr(0, 16);
  }
  for (int subject : cross_fit_pattern.empty() ? std::set<int>{} : o.train_subjects) {
    std::string path = cross_fit_pattern;
    path.replace(path.find("%d"), 2, std::to_string(subject));
    Result<JointModelFile> model = ReadJointModelFile(path);
    if (!model.ok()) {
      std::fprintf(stderr, "depthcap eval: %s\n", model.status().ToString().c_str());
      return 1;
    }
    without.emplace(subject, std::move(*model));
    o.cross_fit = cross_fit_pattern;
  }
  std::vector<EvalSequence> sequences;
  if (without.empty()) {
    sequences = LoadOrCache(*seqs, joint_model ? &joint_model->forest : nullptr,
                            joint_model ? joint_model->sha256 : "morphological", cache);
  } else {
    std::map<int, LiveModel> models;
    for (const auto& [subject, m] : without) models[subject] = {&m.forest, m.sha256};
    sequences = LoadCrossFitted(*seqs, {&joint_model->forest, joint_model->sha256}, models, cache);
  }
  const EvalResults results = Evaluate(o, sequences);
  const std::string md = FormatReport(results);
  const Status written = WriteReport(report, results, md);
  if (!written.ok()) std::fprintf(stderr, "depthcap eval: %s\n", written.ToString().c_str());
  std::fputs(md.c_str(), stdout);
  std::fputs(Headline(results).c_str(), stdout);
  return written.ok() ? 0 : 1;
}

const CommandRegistration kEval{
    "eval",
    "--data DIR --report OUTDIR [--train-subjects 1,3,5,7] [--test-subjects 2,4,6,8] "
    "[--descriptor paper|both|shape|depth|body] [--feature-weight W] [--body-weight W] [--projection-weight W] "
    "[--pose-weight W] [--pose-body-weight W] [--pose-projection-weight W] "
    "[--window N] [--shortlist N] [--neighbours K] [--ranking votes|bound] "
    "[--action-shortlist N (0: exact search)] [--db-skeleton live|stored] [--scale frame|steady] "
    "[--silhouette-front MM] [--silhouette-cover MM] [--silhouette-cap MM] [--silhouette-feet 0|1] "
    "[--joint-model FILE [--cross-fit-models PATTERN]] [--limit N] [--cache FILE] [--quick]",
    "action recognition and joint error of the matcher on MSR Action3D", RunEval};

}  // namespace
}  // namespace depthcap::app
