// depthcap train-pose: trains the per-pixel joint estimator (lib/forest) on MSR
// Action3D recordings with their skeletons, or on the synthetic performer with its
// exact joints, and writes the model file.
//
//   --data DIR         the MSR Action3D folder (depth/ and skeleton/)
//   --synthetic        instead: the synthetic performer (synthetic_frames.h), what a
//                      product may ship; --phases N frames per motion and height,
//                      --random-poses N every Nth of them a random pose (default 2),
//                      --bvh A.bvh,B.bvh motions of BVH files rendered as well
//   --subjects 1,3,..  the training subjects (default 1,3,5,7: the default split's)
//   --frame-step N     every N-th frame of each sequence (default 2)
//   --pixels N         random person pixels per frame (default 300)
//   --mirror 0|1       also each frame mirrored, left and right swapped (MirrorFrame;
//                      default 1)
//   --seed, --trees, --depth, --features, --thresholds, --min-leaf, --modes,
//   --vote-radius,
//   --threads          TrainOptions (lib/forest/train.h); the model does not depend
//                      on --threads
//   --out MODEL        the model file (lib/forest/model_bytes.h's format)
//
// The person's pixels are SegmentPerson's mask, as at inference; frames whose truth
// lacks a joint, or where no person is found, are skipped.
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "app/depthcap/msr_frames.h"
#include "app/depthcap/synthetic_frames.h"
#include "lib/forest/model_bytes.h"
#include "lib/forest/rng.h"
#include "lib/forest/train.h"
#include "lib/io/msr_action3d.h"
#include "lib/performer/bvh_motion.h"
#include "lib/performer/motion.h"
#include "lib/segment/segment.h"
#include "platform/fs/atomic_file.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

struct LoadCounts {
  size_t sequences = 0, frames = 0, skipped = 0, mirrored = 0;
};

// Adds a frame (and, with `mirror`, its mirror image) to `set`, counted in *counts.
void AddFrame(const DepthFrame& frame, const Mask& mask, const Skeleton& truth, int pixels, bool mirror, uint64_t seed,
              uint64_t frame_id, forest::TrainingSet* set, LoadCounts* counts) {
  if (set->AddFrame(frame, mask, truth, pixels, forest::SubSeed(seed, frame_id)) == 0) {
    ++counts->skipped;
    return;
  }
  ++counts->frames;
  if (!mirror) return;
  const forest::MirroredFrame m = forest::MirrorFrame(frame, mask, truth);
  if (set->AddFrame(m.frame, m.mask, m.truth, pixels, forest::SubSeed(seed, frame_id | uint64_t{1} << 40)) > 0)
    ++counts->mirrored;
}

// The synthetic performer's training frames (synthetic_frames.h) into `set`.
void LoadSyntheticFrames(const SyntheticTrainingOptions& synthetic, int pixels, bool mirror, uint64_t seed,
                         forest::TrainingSet* set, LoadCounts* counts) {
  const size_t motions = MotionNames().size() + synthetic.extra_motions.size();
  const size_t total = motions * synthetic.heights_mm.size() * static_cast<size_t>(synthetic.phases);
  Progress progress("train-pose: synthetic frames", total);
  uint64_t frame_id = 0;
  ForEachSyntheticTrainingFrame(synthetic, [&](const DepthFrame& frame, const Mask& mask, const Skeleton& truth) {
    progress.Update(static_cast<size_t>(frame_id));
    AddFrame(frame, mask, truth, pixels, mirror, seed, frame_id++, set, counts);
  });
  progress.Finish();
}

// The motions of the BVH files, in place (the placement is the training's); false
// (reported, naming the file) when one cannot be read or lacks a joint.
bool LoadBvhMotions(const std::vector<std::string>& paths, std::vector<MotionClip>* out) {
  for (const std::string& path : paths) {
    Result<BvhClip> clip = ReadBvhFile(path);
    BvhImportOptions in_place;
    in_place.keep_travel = false;
    Result<MotionClip> motion = clip.ok() ? MotionFromBvh(*clip, in_place) : Result<MotionClip>(clip.status());
    if (!motion.ok()) {
      std::fprintf(stderr, "depthcap train-pose: --bvh: %s\n", motion.status().ToString().c_str());
      return false;
    }
    out->push_back(std::move(*motion));
  }
  return true;
}

// Adds every `step`-th frame of the sequences to `set`; false (reported) on a read error.
bool LoadFrames(const std::vector<MsrSequence>& seqs, int step, int pixels, bool mirror, uint64_t seed,
                forest::TrainingSet* set, LoadCounts* counts) {
  Progress progress("train-pose: frames", seqs.size());
  uint64_t frame_id = 0;
  for (size_t s = 0; s < seqs.size(); ++s) {
    progress.Update(s, seqs[s].name());
    const bool read = ForEachMsrFrame(
        "train-pose", seqs[s], static_cast<size_t>(step), [&](const DepthFrame& frame, const Skeleton& gt) {
          const Result<Segmentation> person =
              HasEveryJoint(gt) ? SegmentPerson(frame) : Result<Segmentation>(Status::NotFound("no truth"));
          if (person.ok()) {
            AddFrame(frame, person->mask, gt, pixels, mirror, seed, frame_id, set, counts);
          } else {
            ++counts->skipped;
          }
          ++frame_id;
        });
    if (!read) return false;
    ++counts->sequences;
  }
  progress.Finish();
  return true;
}

void PrintHelp() {
  std::printf(
      "usage: depthcap train-pose (--data DIR [--subjects 1,3,5,7] [--frame-step N]\n"
      "                            | --synthetic [--phases N] [--random-poses N] [--bvh A.bvh,B.bvh])\n"
      "                           [--pixels N] [--mirror 0|1] [--seed N]\n"
      "                           [--trees N] [--depth N] [--features N] [--thresholds N] [--min-leaf N]\n"
      "                           [--modes N] [--vote-radius MM] [--threads N] --out MODEL\n"
      "  --data DIR        MSR Action3D folder (depth/, skeleton/)\n"
      "  --synthetic       the synthetic performer instead: every built-in motion, 4 heights, in generated rooms\n"
      "  --phases N        with --synthetic: frames per motion and height (default 40)\n"
      "  --random-poses N  with --synthetic: every N-th of them a random pose instead (default 2; 0: none)\n"
      "  --bvh LIST        with --synthetic: also the motions of these BVH files (comma-separated), in place\n"
      "  --subjects LIST   training subjects (default 1,3,5,7)\n"
      "  --frame-step N    every N-th frame of a sequence (default 2)\n"
      "  --pixels N        random person pixels per frame (default 300)\n"
      "  --mirror 0|1      also train on each frame mirrored, left and right swapped (default 1)\n"
      "  --seed N          the training's seed (default 1); same seed, same model bytes\n"
      "  --trees N         trees (default 5)\n"
      "  --depth N         maximum tree depth (default 20)\n"
      "  --features N      candidate features per node (default 300)\n"
      "  --thresholds N    candidate thresholds per feature (default 5)\n"
      "  --min-leaf N      pixels a leaf needs at least (default 20)\n"
      "  --modes N         votes per joint per leaf, 1..4 (default 2)\n"
      "  --vote-radius MM  leaves vote with the offsets this short (default 300)\n"
      "  --threads N       trees trained at once (default 1; the model does not depend on it)\n"
      "  --out MODEL       the model file to write\n");
}

int RunTrainPose(const std::vector<std::string>& args) {
  ArgParser p("train-pose", args);
  if (p.HelpRequested()) {
    PrintHelp();
    return 0;
  }
  const std::string data = p.Option("--data", "");
  const bool synthetic = p.Flag("--synthetic");
  SyntheticTrainingOptions synthetic_options;
  synthetic_options.phases = static_cast<int>(p.IntOption("--phases", synthetic_options.phases));
  synthetic_options.random_pose_every =
      static_cast<int>(p.IntOption("--random-poses", synthetic_options.random_pose_every));
  const std::string bvh = p.Option("--bvh", "");
  const std::string out = p.Option("--out", "");
  std::set<int> subjects;
  if (!ParseNumberList(p.Option("--subjects", "1,3,5,7"), 1, 99, &subjects))
    p.Error("--subjects: expected numbers like 1,3,5,7");
  const long step = p.IntOption("--frame-step", 2);
  const long pixels = p.IntOption("--pixels", 300);
  const long mirror = p.IntOption("--mirror", 1);
  forest::TrainOptions o;
  o.seed = static_cast<uint64_t>(p.IntOption("--seed", 1, 0, LONG_MAX));
  o.trees = static_cast<int>(p.IntOption("--trees", o.trees));
  o.max_depth = static_cast<int>(p.IntOption("--depth", o.max_depth));
  o.features = static_cast<int>(p.IntOption("--features", o.features));
  o.thresholds = static_cast<int>(p.IntOption("--thresholds", o.thresholds));
  o.min_leaf = static_cast<int>(p.IntOption("--min-leaf", o.min_leaf));
  o.modes = static_cast<int>(p.IntOption("--modes", o.modes));
  o.threads = static_cast<int>(p.IntOption("--threads", o.threads));
  o.vote_radius_mm = static_cast<int>(p.IntOption("--vote-radius", o.vote_radius_mm));
  if (data.empty() == !synthetic) p.Error("give one of --data DIR (MSR Action3D) or --synthetic");
  const std::vector<std::string> bvh_files = p.Has("--bvh") ? SplitCommaList(bvh) : std::vector<std::string>{};
  if (std::ranges::any_of(bvh_files, [](const std::string& f) { return f.empty(); }))
    p.Error("--bvh: expected BVH files, comma-separated, none empty: '" + bvh + "'");
  if (!bvh.empty() && !synthetic) p.Error("--bvh needs --synthetic");
  if (synthetic_options.phases < 1 || synthetic_options.phases > 10000) p.Error("--phases must be 1..10000");
  if (synthetic_options.random_pose_every < 0 || synthetic_options.random_pose_every > 10000)
    p.Error("--random-poses must be 0..10000");
  if (out.empty()) p.Error("--out MODEL is required");
  if (step < 1 || step > 1000) p.Error("--frame-step must be 1..1000");
  if (pixels < 1 || pixels > 100000) p.Error("--pixels must be 1..100000");
  if (mirror != 0 && mirror != 1) p.Error("--mirror must be 0 or 1");
  const Status options_ok = forest::CheckTrainOptions(o);
  if (!options_ok.ok()) p.Error(options_ok.message());
  if (!p.Finish(0, 0)) return 2;
  forest::TrainingSet set;
  LoadCounts counts;
  const uint64_t frames_seed = forest::SubSeed(o.seed, 1u << 20);
  if (synthetic) {
    if (!LoadBvhMotions(bvh_files, &synthetic_options.extra_motions)) return 1;
    synthetic_options.seed = static_cast<uint32_t>(o.seed);
    LoadSyntheticFrames(synthetic_options, static_cast<int>(pixels), mirror == 1, frames_seed, &set, &counts);
  } else {
    Result<std::vector<MsrSequence>> seqs = ListMsrSequences(data, subjects);
    if (!seqs.ok()) {
      std::fprintf(stderr, "depthcap train-pose: %s\n", seqs.status().ToString().c_str());
      return 1;
    }
    if (!LoadFrames(*seqs, static_cast<int>(step), static_cast<int>(pixels), mirror == 1, frames_seed, &set, &counts))
      return 1;
  }
  const size_t bvh_motions = synthetic_options.extra_motions.size();
  const std::string from = !synthetic         ? std::to_string(counts.sequences) + " sequences"
                           : bvh_motions == 0 ? "the synthetic performer"
                                              : "the synthetic performer and " + std::to_string(bvh_motions) +
                                                    (bvh_motions == 1 ? " BVH motion" : " BVH motions");
  std::printf("train-pose: %s, %zu frames (%zu skipped) + %zu mirrored, %zu pixels, %.1f MB of training data\n",
              from.c_str(), counts.frames, counts.skipped, counts.mirrored, set.size(),
              static_cast<double>(set.bytes()) / 1e6);
  Progress progress("train-pose: trees", 1000);
  const Result<forest::Forest> model = forest::TrainForest(
      set, o, [&](size_t done, size_t total) { progress.Update(total > 0 ? done * 1000 / total : 0); });
  progress.Finish();
  if (!model.ok()) {
    std::fprintf(stderr, "depthcap train-pose: %s\n", model.status().ToString().c_str());
    return 1;
  }
  const std::vector<uint8_t> bytes = forest::SerializeForest(*model);
  const Status wrote = WriteFileAtomically(out, bytes);
  if (!wrote.ok()) {
    std::fprintf(stderr, "depthcap train-pose: %s\n", wrote.ToString().c_str());
    return 1;
  }
  size_t nodes = 0;
  for (const forest::Tree& t : model->trees) nodes += t.nodes.size();
  size_t votes = 0;
  for (const forest::Tree& t : model->trees) votes += t.votes.size();
  std::printf("train-pose: %zu trees, %zu split nodes, %zu leaves, %zu votes, %zu bytes -> %s\n", model->trees.size(),
              nodes, nodes + model->trees.size(), votes, bytes.size(), out.c_str());
  return 0;
}

const CommandRegistration kTrainPose{
    "train-pose",
    "--data DIR [--subjects 1,3,5,7] | --synthetic [--phases N]  [--seed N] [--trees N --depth N ...] --out MODEL",
    "train the per-pixel joint estimator (a regression forest) on MSR Action3D skeletons", RunTrainPose, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
