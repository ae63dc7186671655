// depthcap eval-segment: background removal measured on real MSR Action3D frames, as
// they are (only the person is non-zero) and composited into generated rooms, against
// the bare eq. (1) threshold as the baseline. With --worst N it lists the N frames of
// lowest composited IoU (sequence, frame, room seed) and, with --png-dir, draws each:
// person pixels found (green), missed (red) and wrongly taken (yellow) over the depth.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/image/png.h"
#include "lib/image/rgb_image.h"
#include "lib/io/msr_action3d.h"
#include "lib/segment/segment.h"
#include "lib/synth/room.h"
#include "platform/fs/atomic_file.h"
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

// One evaluated frame, kept while it is among the worst.
struct Case {
  double iou = 1;
  std::string sequence;
  size_t frame_index = 0;
  uint32_t room_seed = 0;
  DepthFrame person;  // the frame as recorded (empty once the case is reported only)
};

struct Tally {
  IoUs as_is, composited, bare_as_is, bare_composited;
  size_t split_as_is = 0, split_composited = 0, floor_composited = 0;
  size_t keep_worst = 0;    // how many of the worst composited cases to keep
  std::vector<Case> worst;  // ascending IoU, at most keep_worst
};

void KeepIfWorst(Tally* t, Case c) {
  if (t->keep_worst == 0) return;
  if (t->worst.size() == t->keep_worst && c.iou >= t->worst.back().iou) return;
  const auto at =
      std::upper_bound(t->worst.begin(), t->worst.end(), c.iou, [](double iou, const Case& k) { return iou < k.iou; });
  t->worst.insert(at, std::move(c));
  if (t->worst.size() > t->keep_worst) t->worst.pop_back();
}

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

void Evaluate(const DepthFrame& frame, uint32_t seed, const std::string& sequence, size_t index, Tally* t) {
  const Mask person = NonZero(frame);
  if (person.count() == 0) return;
  t->as_is.v.push_back(SegmentIoU(frame, person, &t->split_as_is, nullptr));
  t->bare_as_is.v.push_back(MaskIoU(BareThresholdMask(frame), person));
  const Composite scene = CompositePerson(frame, seed);
  const double iou = SegmentIoU(scene.frame, scene.truth, &t->split_composited, &t->floor_composited);
  t->composited.v.push_back(iou);
  t->bare_composited.v.push_back(MaskIoU(BareThresholdMask(scene.frame), scene.truth));
  KeepIfWorst(t, Case{iou, sequence, index, seed, frame});
}

// The composited frame of `c` with the segmentation drawn against the truth, twice
// the size.
RgbImage DrawCase(const Case& c) {
  const Composite scene = CompositePerson(c.person, c.room_seed);
  const Result<Segmentation> seg = SegmentPerson(scene.frame);
  const Mask empty(scene.frame.width, scene.frame.height);
  const Mask& found = seg.ok() ? seg->mask : empty;
  RgbImage img = DepthToImage(scene.frame);
  for (int v = 0; v < img.height; ++v) {
    for (int u = 0; u < img.width; ++u) {
      const bool t = scene.truth.at(u, v), m = found.at(u, v);
      if (!t && !m) continue;
      const Rgb grey = img.Get(u, v);
      const uint8_t g = static_cast<uint8_t>(grey.g / 2);
      img.Set(u, v, t && m ? Rgb{g, 255, g} : t ? Rgb{255, g, g} : Rgb{255, 255, g});
    }
  }
  return Enlarge(img, 2);
}

// Prints the worst cases and, when `png_dir` is set, writes a picture of each.
bool ReportWorst(const Tally& t, const std::string& png_dir) {
  std::printf("worst composited frames:\n");
  for (size_t i = 0; i < t.worst.size(); ++i) {
    const Case& c = t.worst[i];
    std::printf("  %2zu  IoU %.4f  %s frame %zu  room seed %u", i, c.iou, c.sequence.c_str(), c.frame_index,
                c.room_seed);
    if (!png_dir.empty()) {
      const std::string path = png_dir + "/worst-" + std::to_string(i) + ".png";
      const Status written = WriteFileAtomically(path, EncodePng(DrawCase(c)));
      if (!written.ok()) {
        std::fprintf(stderr, "\ndepthcap eval-segment: %s\n", written.ToString().c_str());
        return false;
      }
      std::printf("  %s", path.c_str());
    }
    std::printf("\n");
  }
  return true;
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
  const long worst = p.IntOption("--worst", 0);
  const std::string png_dir = p.Option("--png-dir", "");
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap eval-segment --data DIR [--frames N] [--seed S] [--worst K [--png-dir D]]\n"
        "  DIR: an MSR Action3D folder (depth/ and skeleton/); N frames (default 500),\n"
        "  %zu per sequence, from a seeded shuffle of the sequences.\n"
        "  K: list the K frames of lowest composited IoU; D: write D/worst-<i>.png for each\n"
        "  (green = person found, red = person missed, yellow = wrongly taken).\n",
        kFramesPerSequence);
    return 0;
  }
  if (data.empty()) p.Error("--data DIR is required");
  if (frames <= 0) p.Error("--frames must be positive");
  if (worst < 0) p.Error("--worst must not be negative");
  if (!p.Finish(0, 0)) return 2;
  const Result<std::vector<MsrSequence>> list = ListMsrSequences(data);
  if (!list.ok()) {
    std::fprintf(stderr, "depthcap eval-segment: %s\n", list.status().ToString().c_str());
    return 1;
  }
  const std::vector<size_t> order = ShuffledSequences(list->size(), static_cast<uint32_t>(seed));
  const size_t wanted = static_cast<size_t>(frames);
  Tally t;
  t.keep_worst = static_cast<size_t>(worst);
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
      const uint32_t room_seed = static_cast<uint32_t>(seed) * 100003u + static_cast<uint32_t>(t.as_is.v.size());
      Evaluate(depth->frames[index], room_seed, seq.name(), index, &t);
    }
    progress.Update(t.as_is.v.size(), seq.name());
  }
  progress.Finish();
  PrintCase("as-is", t.as_is, t.bare_as_is, t.split_as_is);
  PrintCase("composited", t.composited, t.bare_composited, t.split_composited);
  std::printf("floor found in %zu/%zu composited frames\n", t.floor_composited, t.composited.v.size());
  std::printf("composited IoU: mean %.4f min %.4f | as-is IoU: mean %.4f min %.4f over %zu frames\n",
              t.composited.Mean(), t.composited.Quantile(0), t.as_is.Mean(), t.as_is.Quantile(0), t.as_is.v.size());
  if (t.keep_worst > 0 && !ReportWorst(t, png_dir)) return 1;
  return 0;
}

const CommandRegistration kEvalSegment{"eval-segment", "--data DIR [--frames N] [--seed S] [--worst K [--png-dir D]]",
                                       "background removal IoU on MSR frames, as they are and in generated rooms",
                                       RunEvalSegment, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
