#include "app/depthcap/eval/report.h"

#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <vector>

#include "app/depthcap/eval/fusion.h"
#include "app/depthcap/eval/plots.h"
#include "lib/image/png.h"
#include "lib/io/msr_action3d.h"
#include "platform/fs/atomic_file.h"

namespace depthcap::app {
namespace {

// printf-style formatting appended to *md.
__attribute__((format(printf, 2, 3))) void Appendf(std::string* md, const char* format, ...) {
  va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  if (n > 0) {
    std::string text(static_cast<size_t>(n) + 1, '\0');
    std::vsnprintf(text.data(), text.size(), format, again);
    text.pop_back();
    *md += text;
  }
  va_end(again);
}

std::string Fmt(const char* f, double a) {
  std::string out;
  Appendf(&out, f, a);
  return out;
}

// "1,3,5,7".
std::string SubjectList(const std::set<int>& subjects) {
  std::string out;
  for (int s : subjects) out += (out.empty() ? "" : ",") + std::to_string(s);
  return out;
}

void PoseRow(std::string* md, const std::string& name, const std::string& acc, const PoseTally& t) {
  char line[512];
  std::snprintf(line, sizeof line, "| %s | %s | %.1f | %.1f | %.1f | %.1f |\n", name.c_str(), acc.c_str(),
                t.mpjpe_abs(), t.mpjpe_root(), t.pck100(), t.p());
  *md += line;
}

// The first paragraph: the split, the frames, the matcher.
std::string Header(const EvalResults& r) {
  const EvalConfig& cfg = r.options.config;
  std::string md = "# depthcap eval: MSR Action3D, cross-subject\n\n";
  Appendf(&md,
          "Train subjects %s (%zu sequences, the database), test subjects %s (%zu sequences). "
          "Frames with a segmented person: %zu of %zu (test: %zu of %zu); only those are scored, except %zu "
          "(test: %zu) whose ground truth is every joint at 0 (the tracker lost the person, mostly while "
          "bending): those are matched like the others but neither scored nor put in a database.\n"
          "Matching: streaming matcher (window %zu live frames, FLANN shortlist of %zu motions from %zu neighbours "
          "per frame, ranked by %s). Whole-sequence action recognition: %s. Database frames' skeleton terms from the "
          "%s skeleton. Root = torso (MSR spine). "
          "Non-descriptor feature weight %.2f (knees/feet/head x %.2f).\n"
          "Everything chosen (top-k, fusion weights, smoothing, the action rule) is chosen on the train subjects "
          "only, by leaving one train subject out (database: the other three); the test subjects are never used "
          "for a choice.%s\n\n",
          SubjectList(r.options.train_subjects).c_str(), r.train_sequences,
          SubjectList(r.options.test_subjects).c_str(), r.test_sequences, r.frames_kept, r.frames_read, r.test_kept,
          r.test_read, r.lost, r.test_lost, cfg.mp.window, cfg.mp.shortlist.max_motions, cfg.mp.shortlist.neighbours,
          cfg.mp.shortlist.ranking == ShortlistRanking::kVotes ? "votes" : "bound",
          cfg.action_sp.max_motions == 0 ? "bound-ordered exact DTW search over every motion (NearestByBound)"
                                         : "FLANN shortlist + pruned DTW",
          (cfg.db_live_skeleton ? "live " + r.options.live_skeleton + " skeleton of enrollment (MotionFrame::live)"
                                : std::string("stored output (ground truth)"))
              .c_str(),
          cfg.spec.weight, cfg.spec.body_weight,
          r.options.cross_fit.empty()
              ? ""
              : (" The train subjects' live skeletons (database frames and leave-one-out queries alike) come "
                 "from joint models trained without their subject (" +
                 r.options.cross_fit + "): no frame's live skeleton comes from a model that saw its person.")
                    .c_str());
  return md;
}

// The feature ablation, the retrieval pose per feature set.
std::string FeatureTable(const EvalResults& r) {
  std::string md;
  md += "## Features (each row adds to the one above); pose = the best frame's skeleton, retargeted\n\n";
  md +=
      "| features | action acc. (full 1-NN DTW) | action acc. (index + pruned DTW, 1-NN) | action acc. (streaming "
      "votes) | "
      "shortlist recall | MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.runs.size(); ++i) {
    const FeatureRun& run = r.runs[i];
    const PoseTally& t = r.runs_pose[i];
    Appendf(&md, "| %s | %.1f | %.1f | %.1f | %.3f | %.1f | %.1f | %.1f | %.1f |\n", run.name.c_str(),
            run.actions.acc_full(), run.actions.acc_short(), run.actions.acc_votes(), run.actions.recall(),
            t.mpjpe_abs(), t.mpjpe_root(), t.pck100(), t.p());
  }
  return md;
}

// Every pose variant, the chosen recipe and its fusion weights.
std::string PoseTable(const EvalResults& r) {
  std::string md;
  md += "\n## Pose (features: " + r.main().name +
        ")\n\n| pose | train LOSO MPJPE root mm | train LOSO p % | "
        "MPJPE abs mm | MPJPE root mm | PCK@100 % | p % |\n|---|---|---|---|---|---|---|\n";
  for (const VariantRow& row : r.pose.rows) {
    Appendf(&md, "| %s%s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", row.v.name.c_str(),
            &row == &r.chosen() ? " **(chosen)**" : "", row.train.mpjpe_root(), row.train.p(), row.test.mpjpe_abs(),
            row.test.mpjpe_root(), row.test.pck100(), row.test.p());
  }
  for (const std::string& note : r.pose.notes) md += "\n" + note + "\n";
  md += "\n" + RecipeText(r.chosen().v) + "\n";
  md += "\nFusion weights learned on the train subjects (leave one out): " + FusionText(r.pose.fusion) + "\n";
  return md;
}

// The chosen pose per test subject, then the action rules.
std::string SubjectAndRuleTables(const EvalResults& r) {
  std::string md;
  md +=
      "\nThe chosen pose per test subject:\n\n| subject | frames | MPJPE root mm | PCK@100 % | p % | live skeleton "
      "alone: root mm | p % | "
      "retrieval floor (best database frame by the truth, every 4th frame): root mm | p % | "
      "truth's knees and feet read either way round: root mm | p % |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const SubjectRow& s : r.subjects) {
    Appendf(&md, "| s%02d | %ld | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", s.subject,
            s.chosen.frames, s.chosen.mpjpe_root(), s.chosen.pck100(), s.chosen.p(), s.alone.mpjpe_root(), s.alone.p(),
            s.floor.mean_mm, s.floor.p, s.either.mpjpe_root(), s.either.p());
  }
  const PoseTally& all = r.chosen().test;
  Appendf(&md, "| all | %ld | %.1f | %.1f | %.1f | | | | | %.1f | %.1f |\n", all.frames, all.mpjpe_root(), all.pck100(),
          all.p(), r.either_all.mpjpe_root(), r.either_all.p());
  md += "\n## Action rule (features: " + r.main().name + ")\n\n| rule | train LOSO % | test % |\n|---|---|---|\n";
  for (size_t i = 0; i < r.rules.size(); ++i) {
    md += "| " + r.rules[i].name + (i == r.rule ? " **(chosen)**" : "") + " | " + Fmt("%.1f", r.rules[i].train_loso) +
          " | " + Fmt("%.1f", r.rules[i].test) + " |\n";
  }
  return md;
}

// The chosen pose against the shipped constants, plain DTW and the live skeleton.
std::string Baselines(const EvalResults& r) {
  std::string md;
  md += "\n## Baselines (features: " + r.main().name +
        ", pose: the chosen variant)\n\n| method | action acc. | MPJPE abs mm | MPJPE root mm | PCK@100 % | p % "
        "|\n|---|---|---|---|---|---|\n";
  PoseRow(&md, "shortlist + pruned DTW (ours)", Fmt("%.1f", r.action_accuracy()), r.chosen().test);
  PoseRow(&md,
          std::string("the same with the daemon's ") +
              (r.options.live_skeleton == "morphological" ? "LearnedPoseRecipe()" : "JointModelPoseRecipe()") +
              " constants (the live bias its database's where the joints differ)",
          Fmt("%.1f", r.action_accuracy()), r.shipped);
  if (!r.options.quick)
    PoseRow(&md, "plain DTW over every motion, no shortlist", Fmt("%.1f", r.main().actions.acc_full()), r.plain_dtw);
  PoseRow(&md,
          "live " + r.options.live_skeleton +
              Fmt(" skeleton alone (failed on %.0f frames, not scored)", static_cast<double>(r.live_failed)),
          "-", r.live);
  if (!r.options.quick) {
    const double frames = static_cast<double>(r.stream_frames);
    Appendf(&md,
            "\nStreaming matcher (the daemon's path): the shortlist's best motion is the exhaustive one on "
            "%.3f of %ld frames (same action: %.3f); pose as above (shortlist vs plain DTW rows).\n",
            r.stream_frames ? static_cast<double>(r.stream_same) / frames : 0.0, r.stream_frames,
            r.stream_frames ? static_cast<double>(r.stream_same_action) / frames : 0.0);
  }
  return md;
}

// Sequence-level recall per shortlist, and the exhaustive 1-NN's DTW work.
std::string ShortlistTable(const EvalResults& r) {
  std::string md;
  md += "\n## Shortlist: sequence-level recall of the exhaustive 1-NN (features: " + r.main().name +
        ")\n\n"
        "| shortlist | recall | action acc. | motions DTW'd per query | ms per query: exhaustive | ms per query: "
        "shortlist |\n|---|---|---|---|---|---|\n";
  for (const ShortlistRow& row : r.shortlists) {
    const double n = row.r.queries ? static_cast<double>(row.r.queries) : 1.0;
    Appendf(&md, "| %s | %.3f | %.1f | %.1f | %.1f | %.1f |\n", row.name.c_str(), row.r.recall(), row.r.acc_short(),
            static_cast<double>(row.r.visited) / n, 1000 * row.r.seconds_full / n, 1000 * row.r.seconds_short / n);
  }
  Appendf(&md,
          "\nDTW work for the exhaustive 1-NN (features %s): %llu pairs, %llu pruned by LB_Kim, %llu by LB_Keogh, "
          "%llu abandoned, %llu cells.\n",
          r.main().name.c_str(), static_cast<unsigned long long>(r.main().actions.dtw.pairs),
          static_cast<unsigned long long>(r.main().actions.dtw.pruned_by_kim),
          static_cast<unsigned long long>(r.main().actions.dtw.pruned_by_keogh),
          static_cast<unsigned long long>(r.main().actions.dtw.abandoned),
          static_cast<unsigned long long>(r.main().actions.dtw.cells));
  return md;
}

// Per action, per joint, and what the plots show.
std::string PerActionAndJoint(const EvalResults& r) {
  std::string md;
  md += "\n## Per-action accuracy (shortlist + DTW)\n\n| action | right / total |\n|---|---|\n";
  const auto& confusion = r.main().actions.confusion;
  for (int a = 1; a <= 20; ++a) {
    int row = 0;
    for (int v : confusion[static_cast<size_t>(a)]) row += v;
    Appendf(&md, "| %02d %s | %d / %d |\n", a, MsrActionName(a),
            confusion[static_cast<size_t>(a)][static_cast<size_t>(a)], row);
  }
  md +=
      "\n## Per-joint root-relative error, mm (ours, plain DTW, morphological, retrieval only)\n\n| joint | ours | "
      "plain DTW | morph | retrieval |\n|---|---|---|---|---|\n";
  for (size_t j = 0; j < kJointCount; ++j) {
    auto mean = [&](const PoseTally& t) {
      return t.joint_count[j] ? t.joint_sum[j] / static_cast<double>(t.joint_count[j]) : 0.0;
    };
    Appendf(&md, "| %s | %.1f | %.1f | %.1f | %.1f |\n", std::string(JointName(static_cast<Joint>(j))).c_str(),
            mean(r.chosen().test), mean(r.plain_dtw), mean(r.live), mean(r.pose.rows[0].test));
  }
  md +=
      "\nPlots: confusion.png (rows: true action 1-20, columns: predicted, 0 = none; darker = larger share), "
      "error_cdf.png (share of frames vs root-relative mean joint error 0-450 mm; red ours, green plain DTW, "
      "blue morphological, orange retrieval only; grey line 150 mm), joint_error.png (per joint in the order above, "
      "same colours; grid every 50 mm).\n";
  return md;
}

// The report's curves and bars: ours, plain DTW, the live skeleton, retrieval only.
std::vector<const PoseTally*> Plotted(const EvalResults& r) {
  return {&r.chosen().test, &r.plain_dtw, &r.live, &r.pose.rows[0].test};
}

}  // namespace

std::string FormatReport(const EvalResults& r) {
  return Header(r) + FeatureTable(r) + PoseTable(r) + SubjectAndRuleTables(r) + Baselines(r) + ShortlistTable(r) +
         PerActionAndJoint(r);
}

std::string RecipeText(const PoseVariant& v) {
  std::string text;
  Appendf(&text,
          "Chosen pose recipe (lib/pose/refine.h PoseRecipe): top_motions %zu, nearest_frames %zu, "
          "nearness_power %.1f, silhouette %s, fuse %d, smooth_alpha %.2f.",
          v.top_k, v.near_k, static_cast<double>(v.nearness),
          v.silhouette ? Fmt("tau_mm %.0f", static_cast<double>(*v.silhouette)).c_str() : "none", v.fuse ? 1 : 0,
          static_cast<double>(v.smooth));
  if (v.IsRecipe() && v.vote_window == 0) return text;
  text += " It adds steps a PoseRecipe lacks (app/depthcap/eval/untaken.h), so the daemon cannot ship it as it is:";
  if (v.keep < 1.0f) text += Fmt(" robust mean keep_share %.2f;", static_cast<double>(v.keep));
  if (v.widen) text += Fmt(" widen above %.0f mm;", static_cast<double>(*v.widen));
  if (v.calibration) text += " calibration;";
  if (v.per_part) text += " silhouette weights per part;";
  if (v.differential) text += " differential live skeleton;";
  if (v.smooth_ext) text += Fmt(" hands and feet smoothed with alpha %.2f;", static_cast<double>(*v.smooth_ext));
  if (v.vote_window > 0) text += " pools within the voted action (" + std::to_string(v.vote_window) + " frames);";
  text.back() = '.';
  return text;
}

std::string Headline(const EvalResults& r) {
  const PoseTally& t = r.chosen().test;
  std::string line;
  Appendf(&line, "action accuracy: %.1f%% | p: %.1f%% | mpjpe-root: %.1f mm | pck@100: %.1f%%\n", r.action_accuracy(),
          t.p(), t.mpjpe_root(), t.pck100());
  return line;
}

Status WriteReport(const std::string& dir, const EvalResults& r, const std::string& markdown) {
  std::error_code made;
  std::filesystem::create_directories(dir, made);  // a missing OUTDIR is made, not an error
  const std::vector<const PoseTally*> tallies = Plotted(r);
  const std::pair<std::string, RgbImage> plots[] = {{"confusion.png", ConfusionImage(r.main().actions.confusion)},
                                                    {"error_cdf.png", CdfImage(tallies)},
                                                    {"joint_error.png", JointImage(tallies)}};
  for (const auto& [name, image] : plots) {
    const Status s = WriteFileAtomically(dir + "/" + name, EncodePng(image));
    if (!s.ok()) return s;
  }
  return WriteFileAtomically(dir + "/report.md", std::vector<uint8_t>(markdown.begin(), markdown.end()));
}

}  // namespace depthcap::app
