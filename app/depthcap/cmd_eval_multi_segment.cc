// depthcap eval-multi-segment: SegmentPeople (lib/segment/people.h) measured on
// rendered scenes of 1-4 people (lib/performer/scene.h) against the renderer's exact
// per-person visible masks: per layout and number of people, true people missed and
// false people found per frame, and the mean IoU of each found person with their
// truth. With --data it also checks, on MSR Action3D frames (as they are and
// composited into rooms), that SegmentPeople's nearest person is SegmentPerson's mask.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/io/msr_action3d.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "lib/segment/people.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

// A true person counts as missed only when at least this share of them (of what the
// camera would see of them alone) is visible; found people match truth at this IoU.
constexpr double kVisibleShare = 0.5;
constexpr double kMatchIoU = 0.3;

struct Row {
  std::string layout;
  int people = 0;
  size_t frames = 0, visible = 0, missed = 0, false_people = 0, matched = 0, hidden_found = 0, hidden = 0;
  double iou_sum = 0, iou_min = 1, ms = 0;
};

struct Args {
  long seeds = 3, frames = 8, max_people = 4;
  int width = 320, height = 240;
  std::string data;
  long msr_frames = 300;
};

Mask NonZero(const DepthFrame& f) {
  Mask m(f.width, f.height);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = f.depth_mm[i] != 0;
  return m;
}

// One frame of a scene into `row`.
void EvaluateFrame(const PerformerRenderer& renderer, const std::vector<PerformerInstance>& people, uint32_t seed,
                   Row* row) {
  const MultiPerformerFrame f = renderer.RenderPeople(people, seed);
  const auto start = std::chrono::steady_clock::now();
  const Result<PeopleSegmentation> seg = SegmentPeople(f.frame);
  row->ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::vector<Mask> found;
  if (seg.ok())
    for (const SegmentedPerson& p : seg->people) found.push_back(p.mask);
  const PeopleMatch m = MatchPeople(found, f.visible, kMatchIoU);
  ++row->frames;
  for (size_t k = 0; k < people.size(); ++k) {
    const size_t alone = renderer.RenderPeople({people[k]}, seed, false).visible[0].count();
    const bool enough = static_cast<double>(f.visible[k].count()) >= kVisibleShare * static_cast<double>(alone);
    const bool matched = m.found_of_truth[k] >= 0;
    if (enough) {
      ++row->visible;
      row->missed += !matched;
    } else {
      ++row->hidden;
      row->hidden_found += matched;
    }
    if (!matched) continue;
    ++row->matched;
    row->iou_sum += m.iou_of_truth[k];
    row->iou_min = std::min(row->iou_min, m.iou_of_truth[k]);
  }
  for (int t : m.truth_of_found) row->false_people += t < 0;
}

Status EvaluateScene(const Args& a, const std::string& layout, int people, uint32_t seed, Row* row) {
  const std::vector<std::string>& motions = MotionNames();
  Result<MotionClip> first = ProceduralMotion(motions[seed % motions.size()]);
  if (!first.ok()) return first.status();
  SceneOptions options;
  options.people = people;
  options.layout = layout;
  options.seed = seed;
  const Result<Scene> scene = MakeScene(options, std::move(*first));
  if (!scene.ok()) return scene.status();
  const PerformerRenderer renderer(SceneRoom(*scene, seed), a.width, a.height);
  for (long i = 0; i < a.frames; ++i) {
    const double t = scene->loop_s * (static_cast<double>(i) + 0.5) / static_cast<double>(a.frames);
    EvaluateFrame(renderer, SceneAt(*scene, t), FrameSeed(seed, static_cast<uint64_t>(i)), row);
  }
  return Status::Ok();
}

void PrintRows(const std::vector<Row>& rows) {
  std::printf("%-13s %6s %6s %8s %8s %8s %8s %10s %8s %8s\n", "layout", "people", "frames", "visible", "missed/f",
              "false/f", "IoU mean", "IoU min", "hidden", "ms/f");
  for (const Row& r : rows) {
    const double n = static_cast<double>(std::max<size_t>(r.frames, 1));
    char hidden[32];
    std::snprintf(hidden, sizeof hidden, "%zu/%zu", r.hidden_found, r.hidden);
    std::printf("%-13s %6d %6zu %8zu %8.3f %8.3f %8.4f %10.4f %8s %8.1f\n", r.layout.c_str(), r.people, r.frames,
                r.visible, static_cast<double>(r.missed) / n, static_cast<double>(r.false_people) / n,
                r.matched ? r.iou_sum / static_cast<double>(r.matched) : 0.0, r.matched ? r.iou_min : 0.0, hidden,
                r.ms / n);
  }
}

// SegmentPeople's nearest against SegmentPerson on MSR frames: same mask, and how
// many frames give more than one person.
int CompareOnMsr(const Args& a) {
  const Result<std::vector<MsrSequence>> list = ListMsrSequences(a.data);
  if (!list.ok()) {
    std::fprintf(stderr, "depthcap eval-multi-segment: %s\n", list.status().ToString().c_str());
    return 1;
  }
  size_t frames = 0, same = 0, extra = 0, both_none = 0;
  const size_t wanted = static_cast<size_t>(a.msr_frames);
  Progress progress("eval-multi-segment msr", wanted);
  for (size_t s = 0; s < list->size() && frames < wanted; ++s) {
    const Result<DepthSequence> depth = ReadMsrDepth((*list)[s].depth_path);
    if (!depth.ok()) {
      std::fprintf(stderr, "depthcap eval-multi-segment: %s\n", depth.status().ToString().c_str());
      return 1;
    }
    const size_t n = depth->frames.size();
    for (size_t k = 0; k < 3 && frames < wanted; ++k) {
      const DepthFrame& as_is = depth->frames[n * (2 * k + 1) / 6];
      if (NonZero(as_is).count() == 0) continue;
      const DepthFrame composited = CompositePerson(as_is, static_cast<uint32_t>(frames + 1)).frame;
      for (const DepthFrame* f : {&as_is, &composited}) {
        const Result<Segmentation> one = SegmentPerson(*f);
        const Result<PeopleSegmentation> all = SegmentPeople(*f);
        ++frames;
        if (!all.ok()) continue;
        extra += all->people.size() > 1;
        if (!one.ok()) {
          both_none += all->people.empty();
          same += all->people.empty();
          continue;
        }
        same += !all->people.empty() && all->people[0].mask.data == one->mask.data;
      }
    }
    progress.Update(frames, (*list)[s].name());
  }
  progress.Finish();
  std::printf(
      "msr: nearest person == SegmentPerson's mask in %zu/%zu frames (%zu with nobody in both); "
      "more than one person in %zu\n",
      same, frames, both_none, extra);
  return 0;
}

// Whether to run; *code is the exit code when not (0 after --help, 2 on bad arguments).
bool ParseArgs(const std::vector<std::string>& args, Args* a, int* code) {
  ArgParser p("eval-multi-segment", args);
  a->seeds = p.IntOption("--seeds", 3);
  a->frames = p.IntOption("--frames", 8);
  a->max_people = p.IntOption("--people", 4);
  a->data = p.Option("--data", "");
  a->msr_frames = p.IntOption("--msr-frames", 300);
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap eval-multi-segment [--seeds S] [--frames F] [--people N] [--data DIR [--msr-frames M]]\n"
        "  every scene layout for 1..N people (default 4), seeds 1..S (default 3), F frames\n"
        "  (default 8) spread over each scene's loop, 320x240: per layout and number of\n"
        "  people, people missed (with at least %.0f%% of them visible) and false people per\n"
        "  frame, IoU of the people found (matched at IoU >= %.1f), how many of the mostly\n"
        "  hidden were found, ms per frame.\n"
        "  DIR: an MSR Action3D folder; M frames (default 300) as they are and composited:\n"
        "  SegmentPeople's nearest person against SegmentPerson's mask.\n",
        100 * kVisibleShare, kMatchIoU);
    *code = 0;
    return false;
  }
  if (a->seeds <= 0 || a->frames <= 0) p.Error("--seeds and --frames must be positive");
  if (a->max_people < 1 || a->max_people > kMaxScenePeople) p.Error("--people must be 1..4");
  if (a->msr_frames <= 0) p.Error("--msr-frames must be positive");
  *code = 2;
  return p.Finish(0, 0);
}

int RunEvalMultiSegment(const std::vector<std::string>& args) {
  Args a;
  int code = 0;
  if (!ParseArgs(args, &a, &code)) return code;
  std::vector<Row> rows;
  for (const std::string& layout : SceneLayoutNames()) {
    for (int people = 1; people <= a.max_people; ++people) {
      if (!CheckSceneLayout(people, layout).ok()) continue;
      Row row{layout, people};
      for (long seed = 1; seed <= a.seeds; ++seed) {
        const Status s = EvaluateScene(a, layout, people, static_cast<uint32_t>(seed), &row);
        if (!s.ok()) {
          std::fprintf(stderr, "depthcap eval-multi-segment: %s\n", s.ToString().c_str());
          return 1;
        }
      }
      rows.push_back(row);
    }
  }
  PrintRows(rows);
  return a.data.empty() ? 0 : CompareOnMsr(a);
}

const CommandRegistration kEvalMultiSegment{
    "eval-multi-segment", "[--seeds S] [--frames F] [--people N] [--data DIR [--msr-frames M]]",
    "several-people segmentation against rendered scenes' exact masks; with --data, single-person parity on MSR",
    RunEvalMultiSegment, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
