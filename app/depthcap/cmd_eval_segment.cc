// depthcap eval-segment: background removal measured on real MSR Action3D frames, as
// they are (only the person is non-zero) and composited into generated rooms, against
// the bare eq. (1) threshold as the baseline.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/io/msr_action3d.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

constexpr size_t kFramesPerSequence = 5;

// IoU values of one case, summarised.
struct IoUs {
  std::vector<double> v;
  double Mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0 : s / static_cast<double>(v.size());
  }
  double Quantile(double q) const {
    if (v.empty()) return 0;
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s[static_cast<size_t>(q * static_cast<double>(s.size() - 1))];
  }
};

struct Tally {
  IoUs as_is, composited, bare_as_is, bare_composited;
  size_t split_as_is = 0, split_composited = 0, floor_composited = 0;
};

Mask NonZero(const DepthFrame& f) {
  Mask m(f.width, f.height);
  for (size_t i = 0; i < m.data.size(); ++i) m.data[i] = f.depth_mm[i] != 0;
  return m;
}

double SegmentIoU(const DepthFrame& f, const Mask& truth, size_t* split, size_t* floor) {
  const Result<Segmentation> seg = SegmentPerson(f);
  if (!seg.ok()) return 0;
  *split += seg->background_split;
  if (floor) *floor += seg->floor_removed;
  return MaskIoU(seg->mask, truth);
}

void Evaluate(const DepthFrame& frame, uint32_t seed, Tally* t) {
  const Mask person = NonZero(frame);
  if (person.count() == 0) return;
  t->as_is.v.push_back(SegmentIoU(frame, person, &t->split_as_is, nullptr));
  t->bare_as_is.v.push_back(MaskIoU(BareThresholdMask(frame), person));
  const Composite scene = CompositePerson(frame, seed);
  t->composited.v.push_back(SegmentIoU(scene.frame, scene.truth, &t->split_composited, &t->floor_composited));
  t->bare_composited.v.push_back(MaskIoU(BareThresholdMask(scene.frame), scene.truth));
}

// Sequence order: a seeded shuffle of all sequences (so any N spreads over actions
// and subjects).
std::vector<size_t> ShuffledSequences(size_t n, uint32_t seed) {
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  for (size_t i = n; i > 1; --i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(order[i - 1], order[static_cast<size_t>((state >> 33) % i)]);
  }
  return order;
}

void PrintCase(const char* name, const IoUs& ours, const IoUs& bare, size_t split) {
  std::printf("%-11s IoU mean %.4f  min %.4f  p5 %.4f  p50 %.4f | split used %zu/%zu | bare eq.1 mean %.4f min %.4f\n",
              name, ours.Mean(), ours.Quantile(0), ours.Quantile(0.05), ours.Quantile(0.5), split, ours.v.size(),
              bare.Mean(), bare.Quantile(0));
}

int RunEvalSegment(const std::vector<std::string>& args) {
  ArgParser p("eval-segment", args);
  const std::string data = p.Option("--data", "");
  const long frames = p.IntOption("--frames", 500);
  const long seed = p.IntOption("--seed", 1);
  if (p.HelpRequested()) {
    std::printf("usage: depthcap eval-segment --data DIR [--frames N] [--seed S]\n"
                "  DIR: an MSR Action3D folder (depth/ and skeleton/); N frames (default 500),\n"
                "  %zu per sequence, from a seeded shuffle of the sequences.\n", kFramesPerSequence);
    return 0;
  }
  if (data.empty()) p.Error("--data DIR is required");
  if (frames <= 0) p.Error("--frames must be positive");
  if (!p.Finish(0, 0)) return 2;
  const Result<std::vector<MsrSequence>> list = ListMsrSequences(data);
  if (!list.ok()) {
    std::fprintf(stderr, "depthcap eval-segment: %s\n", list.status().ToString().c_str());
    return 1;
  }
  const std::vector<size_t> order = ShuffledSequences(list->size(), static_cast<uint32_t>(seed));
  const size_t wanted = static_cast<size_t>(frames);
  Tally t;
  Progress progress("eval-segment", wanted);
  for (size_t k = 0; k < order.size() && t.as_is.v.size() < wanted; ++k) {
    const MsrSequence& seq = (*list)[order[k]];
    const Result<DepthSequence> depth = ReadMsrDepth(seq.depth_path);
    if (!depth.ok()) {
      std::fprintf(stderr, "depthcap eval-segment: %s\n", depth.status().ToString().c_str());
      return 1;
    }
    const size_t n = depth->frames.size();
    for (size_t f = 0; f < kFramesPerSequence && t.as_is.v.size() < wanted; ++f) {
      const size_t index = n * (2 * f + 1) / (2 * kFramesPerSequence);
      Evaluate(depth->frames[index], static_cast<uint32_t>(seed) * 100003u + static_cast<uint32_t>(t.as_is.v.size()), &t);
    }
    progress.Update(t.as_is.v.size(), seq.name());
  }
  progress.Finish();
  PrintCase("as-is", t.as_is, t.bare_as_is, t.split_as_is);
  PrintCase("composited", t.composited, t.bare_composited, t.split_composited);
  std::printf("floor found in %zu/%zu composited frames\n", t.floor_composited, t.composited.v.size());
  std::printf("composited IoU: mean %.4f min %.4f | as-is IoU: mean %.4f min %.4f over %zu frames\n",
              t.composited.Mean(), t.composited.Quantile(0), t.as_is.Mean(), t.as_is.Quantile(0), t.as_is.v.size());
  return 0;
}

const CommandRegistration kEvalSegment{
    "eval-segment", "--data DIR [--frames N] [--seed S]",
    "background removal IoU on MSR frames, as they are and in generated rooms", RunEvalSegment};

}  // namespace
}  // namespace depthcap::app
