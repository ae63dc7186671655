// depthcap bench [--data DIR] [--frames N] [--repeat R]
// depthcap bench --dtw FILE [--out DISTANCES] [--repeat R]   (bench_dtw.h)
//
// Times each per-frame stage (segment, contour, descriptor, side/top projection
// descriptors, morphological skeleton, the person's view for the silhouette weights,
// and the silhouette fits of the learned pool's candidates, LearnedPoseRecipe's top
// motions and nearest frames, the live skeleton standing in for each)
// on real frames at 320x240 (MSR Action3D) and 640x480 (raw Kinect frames) and prints
// the median and 90th percentile per stage per frame. Meant to be run on the appliance
// itself: the figures say how much of a frame period the pipeline takes there.
// (Google Benchmark programs in bench/ time the same stages in isolation.)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/bench_dtw.h"
#include "app/depthcap/command.h"
#include "lib/contour/contour.h"
#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/projection.h"
#include "lib/io/msr_action3d.h"
#include "lib/io/recording.h"
#include "lib/pose/refine.h"
#include "lib/pose/silhouette.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"

namespace depthcap::app {
namespace {

using Clock = std::chrono::steady_clock;

struct StageTimes {
  std::vector<double> segment, contour, descriptor, projection, skeleton, view, fits, total;  // microseconds
};

// The candidates RefinePose weighs with the learned recipe.
size_t LearnedPool() {
  const PoseRecipe r = LearnedPoseRecipe();
  return r.top_motions + r.nearest_frames;
}

double Micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

// Runs the stages on one frame; false when no person was found.
bool TimeFrame(const DepthFrame& frame, StageTimes* t) {
  const DescriptorParams params;
  const auto t0 = Clock::now();
  Result<Segmentation> seg = SegmentPerson(frame);
  const auto t1 = Clock::now();
  if (!seg.ok()) return false;
  Result<Contour> contour = ExtractContour(seg->mask, params.sample_count);
  const auto t2 = Clock::now();
  if (contour.ok()) (void)FourierDescriptor(contour->points, params);
  const auto t3 = Clock::now();
  (void)DescribeProjections(frame, seg->mask, ProjectionParams{}, kProjectionDescriptor);
  const auto t4 = Clock::now();
  const Result<Skeleton> live = MorphologicalSkeleton(frame, seg->mask);
  const auto t5 = Clock::now();
  const PersonView view = ViewPerson(frame, seg->mask, ViewStepFor(frame.width));
  const auto t6 = Clock::now();
  for (size_t i = 0; live.ok() && i < LearnedPool(); ++i) (void)FitSilhouette(*live, view, frame.intrinsics);
  const auto t7 = Clock::now();
  t->segment.push_back(Micros(t0, t1));
  t->contour.push_back(Micros(t1, t2));
  t->descriptor.push_back(Micros(t2, t3));
  t->projection.push_back(Micros(t3, t4));
  t->skeleton.push_back(Micros(t4, t5));
  t->view.push_back(Micros(t5, t6));
  t->fits.push_back(Micros(t6, t7));
  t->total.push_back(Micros(t0, t7));
  return true;
}

void Report(const std::string& label, const StageTimes& t) {
  std::printf("%s: %zu frame runs\n", label.c_str(), t.total.size());
  std::printf("  %-12s %10s %10s\n", "stage", "median us", "p90 us");
  const std::string fits = "fits x" + std::to_string(LearnedPool());
  const std::pair<const char*, const std::vector<double>*> rows[] = {
      {"segment", &t.segment},   {"contour", &t.contour}, {"descriptor", &t.descriptor}, {"projection", &t.projection},
      {"skeleton", &t.skeleton}, {"view", &t.view},       {fits.c_str(), &t.fits},       {"total", &t.total}};
  for (const auto& [name, v] : rows) {
    std::printf("  %-12s %10.1f %10.1f\n", name, Percentile(*v, 0.5), Percentile(*v, 0.9));
  }
}

// Up to `count` frames spread over the sequences of an MSR folder.
std::vector<DepthFrame> MsrFrames(const std::string& dir, size_t count) {
  std::vector<DepthFrame> out;
  Result<std::vector<MsrSequence>> list = ListMsrSequences(dir);
  if (!list.ok()) return out;
  const size_t step = std::max<size_t>(1, list->size() / std::max<size_t>(1, count / 4));
  for (size_t i = 0; i < list->size() && out.size() < count; i += step) {
    Result<DepthSequence> seq = ReadMsrDepth((*list)[i].depth_path);
    if (!seq.ok()) continue;
    for (size_t f = 0; f < seq->frames.size() && out.size() < count; f += std::max<size_t>(1, seq->frames.size() / 4)) {
      out.push_back(seq->frames[f]);
    }
  }
  return out;
}

int RunBench(const std::vector<std::string>& args) {
  ArgParser p("bench", args);
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap bench [--data DIR] [--frames N] [--repeat R]\n"
        "       depthcap bench --dtw FILE [--out DISTANCES] [--repeat R]\n"
        "  --data DIR   the shared data folder (default ../shared/data)\n"
        "  --frames N   frames per resolution (default 40)\n"
        "  --repeat R   runs per frame (default 5); with --dtw: timed runs, best kept\n"
        "  --dtw FILE   time our DTW on every pair of FILE's sequences (tools/dtw-compare)\n"
        "  --out PATH   with --dtw: write each pair's distance to PATH\n");
    return 0;
  }
  const std::string data = p.Option("--data", "../shared/data");
  const long frames = p.IntOption("--frames", 40);
  const long repeat = p.IntOption("--repeat", 5);
  const std::string dtw = p.Option("--dtw", "");
  const std::string dtw_out = p.Option("--out", "");
  if (!dtw_out.empty() && dtw.empty()) p.Error("--out needs --dtw");
  if (!p.Finish(0, 0)) return 2;
  if (frames < 1 || repeat < 1) {
    std::fprintf(stderr, "depthcap bench: --frames and --repeat must be at least 1\n");
    return 2;
  }
  if (!dtw.empty()) return RunDtwBench(dtw, dtw_out, repeat);
  struct Set {
    std::string label;
    std::vector<DepthFrame> frames;
  };
  std::vector<Set> sets;
  sets.push_back({"320x240 (MSR Action3D)", MsrFrames(data + "/msr-action3d", static_cast<size_t>(frames))});
  Result<DepthSequence> raw = ReadRecording(data + "/kinect-raw-640x480");
  sets.push_back({"640x480 (raw Kinect frames)", raw.ok() ? raw->frames : std::vector<DepthFrame>{}});
  bool any = false;
  for (const Set& s : sets) {
    if (s.frames.empty()) {
      std::printf("%s: no frames found under %s, skipped\n", s.label.c_str(), data.c_str());
      continue;
    }
    StageTimes t;
    for (long r = 0; r < repeat; ++r) {
      for (const DepthFrame& f : s.frames) TimeFrame(f, &t);
    }
    Report(s.label, t);
    any = true;
  }
  return any ? 0 : 1;
}

const CommandRegistration kBench{"bench", "[--data DIR] [--frames N] [--repeat R] | --dtw FILE [--out PATH]",
                                 "time each per-frame stage on real frames at 320x240 and 640x480", RunBench,
                                 Help::kOwn};

}  // namespace
}  // namespace depthcap::app
