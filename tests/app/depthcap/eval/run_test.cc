// depthcap eval end to end on a small MSR-shaped dataset the test writes itself: the
// synthetic performer (lib/performer) doing three motions, recorded for three people
// as MSR Action3D depth files (tests/support/mat_writer.h) with their exact joints as the
// skeleton files. Two people are the train subjects, the third the test subject.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/depthcap/eval/ablation.h"
#include "app/depthcap/eval/cache.h"
#include "app/depthcap/eval/load.h"
#include "app/depthcap/eval/report.h"
#include "app/depthcap/eval/run.h"
#include "lib/io/msr_action3d.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "tests/support/joint_model.h"
#include "tests/support/mat_writer.h"

using namespace depthcap;
using namespace depthcap::app;

namespace {

constexpr size_t kFrames = 16;                                          // per sequence, at MSR's 15 fps
const char* const kMotions[] = {"high_wave", "both_arms_up", "squat"};  // actions 1, 2, 3

// Our joint j is the dataset's joint index[j] (found through MsrToSkeleton itself).
std::array<size_t, kJointCount> MsrIndexOfJoint() {
  MsrSkeleton probe{};
  for (size_t i = 0; i < probe.size(); ++i) probe[i] = {static_cast<float>(i + 1), 0, 1, 1};
  const Skeleton s = MsrToSkeleton(probe, kEvalK);
  std::array<size_t, kJointCount> index{};
  for (size_t j = 0; j < kJointCount; ++j)
    index[j] = static_cast<size_t>(std::lround(s.joints[j].position.x / 1000) - 1);
  return index;
}

// One sequence: DIR/depth/aAA_sSS_e01_sdepth.mat (MSR units) and
// DIR/skeleton/aAA_sSS_e01_skeleton3D.txt (metres; the joints depthcap does not use
// at the torso).
void WriteSequence(const std::string& dir, int action, int subject) {
  const Result<MotionClip> motion = ProceduralMotion(kMotions[action - 1]);
  REQUIRE(motion.ok());
  BodyShape body = motion->body;
  body.height_mm = 1600 + 100 * subject;
  Placement where;
  where.x_mm = 60.0 * (subject - 2), where.z_mm = 2400 + 80.0 * subject;
  const PerformerRenderer renderer(RandomRoom(static_cast<uint32_t>(subject), where.x_mm, where.z_mm), kMsrWidth,
                                   kMsrHeight);
  const std::array<size_t, kJointCount> index = MsrIndexOfJoint();
  const size_t plane = static_cast<size_t>(kMsrWidth) * kMsrHeight;
  std::vector<double> depth(plane * kFrames);
  std::ostringstream joints;
  for (size_t t = 0; t < kFrames; ++t) {
    const Pose pose = SampleMotion(*motion, static_cast<double>(t) / kMsrFps);
    const PerformerFrame f =
        renderer.Render(body, pose, where, FrameSeed(static_cast<uint32_t>(10 * action + subject), t));
    for (int c = 0; c < kMsrWidth; ++c) {
      for (int r = 0; r < kMsrHeight; ++r) {
        depth[t * plane + static_cast<size_t>(c) * kMsrHeight + static_cast<size_t>(r)] =
            f.frame.at(c, r) * kMsrDepthUnitsPerMetre / 1000.0;
      }
    }
    std::array<Point3, 20> msr;
    msr.fill(f.truth[Joint::kTorso].position);
    for (size_t j = 0; j < kJointCount; ++j) msr[index[j]] = f.truth.joints[j].position;
    for (const Point3& p : msr) joints << p.x / 1000 << ' ' << p.y / 1000 << ' ' << p.z / 1000 << " 1\n";
  }
  char name[32];
  std::snprintf(name, sizeof name, "a%02d_s%02d_e01", action, subject);
  REQUIRE(testing::WriteMat(dir + "/depth/" + name + "_sdepth.mat", "depth", kMsrHeight, kMsrWidth, kFrames, depth));
  std::ofstream(dir + "/skeleton/" + name + "_skeleton3D.txt") << joints.str();
}

// The dataset, written once for every test case.
const std::string& Dataset() {
  static const std::string dir = [] {
    const std::string d = testing::MakeTempDir();
    std::filesystem::create_directories(d + "/depth");
    std::filesystem::create_directories(d + "/skeleton");
    for (int subject = 1; subject <= 3; ++subject) {
      for (int action = 1; action <= 3; ++action) WriteSequence(d, action, subject);
    }
    return d;
  }();
  return dir;
}

EvalOptions QuickOptions() {
  EvalOptions o;
  o.config = DefaultEvalConfig();
  o.train_subjects = {1, 3};
  o.test_subjects = {2};
  o.quick = true;
  return o;
}

// The lines of the Markdown table that follows `heading` (its header and rule excluded).
std::vector<std::string> TableRows(const std::string& md, const std::string& heading) {
  std::vector<std::string> rows;
  std::istringstream in(md.substr(md.find(heading)));
  std::string line;
  bool in_table = false;
  size_t skipped = 0;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) == 0) {
      in_table = true;
      if (skipped++ >= 2) rows.push_back(line);
    } else if (in_table) {
      break;
    }
  }
  return rows;
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a quick eval on a small dataset reports its rows and the recipe it chose", "[eval]") {
  const EvalOptions o = QuickOptions();
  const Result<std::vector<MsrSequence>> seqs = ListMsrSequences(Dataset(), {1, 2, 3});
  REQUIRE(seqs.ok());
  REQUIRE(seqs->size() == 9);
  const std::string cache = testing::MakeTempDir() + "/cache.bin";
  const std::vector<EvalSequence> loaded = LoadOrCache(*seqs, nullptr, "morphological", cache);
  for (const EvalSequence& s : loaded) {
    CHECK(s.frames_read == kFrames);
    CHECK(s.frames.size() >= kFrames / 2);  // the person is found in most frames
  }
  const EvalResults r = Evaluate(o, loaded);
  CHECK(r.train_sequences == 6);
  CHECK(r.test_sequences == 3);
  CHECK(r.frames_read == 9 * kFrames);
  CHECK(r.lost == 0);         // every truth has every joint
  CHECK(r.runs.size() == 1);  // quick: the chosen features only, no shortlist table
  CHECK(r.shortlists.empty());
  const std::string md = FormatReport(r);

  // One feature row; a pose row per variant, the chosen one marked once.
  CHECK(TableRows(md, "## Features").size() == 1);
  const std::vector<std::string> pose = TableRows(md, "## Pose");
  REQUIRE(pose.size() == r.pose.rows.size());
  CHECK(pose[0].rfind("| retrieval: the best frame's skeleton, retargeted |", 0) == 0);
  CHECK(Count(md, "**(chosen)**") == 2);  // the pose and the action rule
  CHECK(pose[r.pose.final_row].find(r.chosen().v.name + " **(chosen)**") != std::string::npos);

  // Rows that could only repeat the chosen mean's figures are not run, and the report
  // says why (this fixture's train subjects choose a single candidate).
  for (const std::string& note : r.pose.notes) CHECK(md.find("\n" + note + "\n") != std::string::npos);
  const bool nearness_left_out = Count(md, "The nearness weighting rows are not run") == 1;
  CHECK(nearness_left_out == (Count(md, "nearest frames weighted by (nearest distance") == 0));

  // The recipe the report prints is the chosen row's, and run as the daemon runs it
  // (RefinePose, PoseSmoother) it gives that row's figures.
  const PoseVariant& chosen = r.chosen().v;
  const std::string recipe = RecipeText(chosen);
  CHECK(md.find("\n" + recipe + "\n") != std::string::npos);
  CHECK(recipe.find("top_motions " + std::to_string(chosen.top_k) + ", nearest_frames " +
                    std::to_string(chosen.near_k)) != std::string::npos);
  CHECK(recipe.find(std::string("fuse ") + (chosen.fuse ? "1" : "0")) != std::string::npos);
  if (chosen.IsRecipe()) {
    const PoseRecipe as_shipped = RecipeOf(chosen, r.pose.fusion);
    const PoseTally again = ScoreVariant(r.main().streams, VariantOf(as_shipped, "as shipped"), as_shipped.fusion);
    CHECK(again.frames == r.chosen().test.frames);
    CHECK(again.root_sum == r.chosen().test.root_sum);
  } else {
    CHECK(recipe.find("the daemon cannot ship it as it is") != std::string::npos);
  }

  // One row per test subject; its frames are every scored test frame.
  const std::vector<std::string> subjects = TableRows(md, "The chosen pose per test subject");
  REQUIRE(subjects.size() == 2);  // s02 and all
  CHECK(subjects[0].rfind("| s02 | " + std::to_string(r.chosen().test.frames) + " |", 0) == 0);
  CHECK(r.chosen().test.frames > 0);

  // The headline.
  const std::string headline = Headline(r);
  CHECK(
      std::regex_match(headline, std::regex("action accuracy: [0-9.]+% \\| p: [0-9.]+% \\| mpjpe-root: [0-9.]+ mm \\| "
                                            "pck@100: [0-9.]+%\n")));

  // The cache gives the same report; the files are written.
  CHECK(FormatReport(Evaluate(o, LoadOrCache(*seqs, nullptr, "morphological", cache))) == md);
  // Not for another live skeleton (a joint model's hash): that cache is not used.
  CHECK(LoadEvalCache(cache, *seqs, "0123abcd").status().code() == StatusCode::kInvalidArgument);
  const std::string out = testing::MakeTempDir() + "/report";
  REQUIRE(WriteReport(out, r, md).ok());
  std::ifstream written(out + "/report.md");
  CHECK(std::string(std::istreambuf_iterator<char>(written), {}) == md);
  for (const char* png : {"confusion.png", "error_cdf.png", "joint_error.png"}) {
    CHECK(std::filesystem::file_size(out + "/" + png) > 100);
  }
}

TEST_CASE("a sequence that cannot be read is named", "[eval]") {
  const std::string dir = testing::MakeTempDir();
  std::filesystem::create_directories(dir + "/depth");
  std::filesystem::create_directories(dir + "/skeleton");
  std::ofstream(dir + "/depth/a01_s01_e01_sdepth.mat") << "not a MATLAB file";
  std::ofstream(dir + "/skeleton/a01_s01_e01_skeleton3D.txt") << "0 0 1 1\n";
  const Result<std::vector<MsrSequence>> seqs = ListMsrSequences(dir, {1});
  REQUIRE(seqs.ok());
  EvalSequence s;
  const Status status = LoadSequence((*seqs)[0], nullptr, &s);
  REQUIRE_FALSE(status.ok());
  CHECK(status.message().find(dir + "/depth/a01_s01_e01_sdepth.mat") != std::string::npos);
  CHECK(s.frames.empty());
}

// Two positions of the same joints, equal to the last bit.
bool SameSkeleton(const Skeleton& a, const Skeleton& b) {
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3 p = a.joints[j].position, q = b.joints[j].position;
    if (!(p.x == q.x && p.y == q.y && p.z == q.z)) return false;
  }
  return true;
}

TEST_CASE("cross-fitted loading: a subject's frames from the model trained without it", "[eval]") {
  const Result<std::vector<MsrSequence>> seqs = ListMsrSequences(Dataset(), {1, 2});
  REQUIRE(seqs.ok());
  REQUIRE(seqs->size() == 6);
  // Two different models: the one for everyone, and the one "without subject 1".
  const forest::Forest& everyone = testing::SmallJointModel();
  forest::Forest one_leaf;
  one_leaf.trees.emplace_back();
  one_leaf.trees[0].leaf_begin = {0, static_cast<uint32_t>(kJointCount)};
  for (size_t j = 0; j < kJointCount; ++j) one_leaf.trees[0].votes.push_back({0, 300, 0, static_cast<uint8_t>(j), 255});
  const std::vector<EvalSequence> loaded =
      LoadCrossFitted(*seqs, {&everyone, "everyone"}, {{1, {&one_leaf, "without-1"}}}, "");
  REQUIRE(loaded.size() == seqs->size());
  for (size_t i = 0; i < loaded.size(); ++i) {
    INFO((*seqs)[i].name());
    CHECK(loaded[i].seq.name() == (*seqs)[i].name());  // the listing's order
    EvalSequence alone;
    REQUIRE(LoadSequence((*seqs)[i], (*seqs)[i].subject == 1 ? &one_leaf : &everyone, &alone).ok());
    REQUIRE(alone.frames.size() == loaded[i].frames.size());
    REQUIRE_FALSE(alone.frames.empty());
    CHECK(SameSkeleton(alone.frames[0].live, loaded[i].frames[0].live));
    CHECK(SameSkeleton(alone.frames.back().live, loaded[i].frames.back().live));
  }
  // And the two models do differ on the same frame.
  EvalSequence other;
  REQUIRE(LoadSequence((*seqs)[0], &everyone, &other).ok());
  CHECK_FALSE(SameSkeleton(other.frames[0].live, loaded[0].frames[0].live));
}

TEST_CASE("weighting rows that cannot change the chosen mean are named", "[eval]") {
  PoseVariant v;
  v.top_k = 1;  // one candidate
  CHECK(WhyWeightsCannotDiffer(v, Weighting::kSilhouette).has_value());
  CHECK(WhyWeightsCannotDiffer(v, Weighting::kNearness).has_value());
  v.top_k = 5;  // five top motions, no nearest frames: only the silhouette can weigh them
  CHECK_FALSE(WhyWeightsCannotDiffer(v, Weighting::kSilhouette).has_value());
  CHECK(WhyWeightsCannotDiffer(v, Weighting::kNearness).has_value());
  v.near_k = 8;
  CHECK_FALSE(WhyWeightsCannotDiffer(v, Weighting::kNearness).has_value());
  v.keep = 0.5f;  // the robust mean weighs every candidate alike
  CHECK(WhyWeightsCannotDiffer(v, Weighting::kNearness)->find("robust") != std::string::npos);
  CHECK(WhyWeightsCannotDiffer(v, Weighting::kSilhouette).has_value());
}
