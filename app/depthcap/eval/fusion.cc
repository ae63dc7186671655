#include "app/depthcap/eval/fusion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lib/pose/point_math.h"
#include "lib/pose/refine.h"

namespace depthcap::app {
namespace {

constexpr size_t kRoot = static_cast<size_t>(Joint::kTorso);

using pose_math::Distance;
using pose_math::Sub;

constexpr int kFusionSteps = 11;  // weights 0, 0.1, .., 1

float StepWeight(int w) { return static_cast<float>(w) / (kFusionSteps - 1); }

// One live joint as LearnFusion weighs it: the retrieved joint (root-relative; the
// root itself absolute), the live joint's difference from it, the truth, and the
// length of that difference (0 for the root, which is always fused).
struct FusionUse {
  Point3 base, d, want;
  float gap;
};

// Joint j of a frame as the fusion sees it: the retrieved skeleton r, the live one l
// (its bias removed) and the truth t, root-relative (the root itself absolute).
FusionUse UseOf(const Skeleton& r, const Skeleton& l, const Skeleton& t, size_t j, const Point3& bias) {
  auto placed = [j](const Skeleton& s) {
    return j == kRoot ? s.joints[j].position : Sub(s.joints[j].position, s.joints[kRoot].position);
  };
  const Point3 base = placed(r), want = placed(t);
  const Point3 d = Sub(j == kRoot ? placed(l) : Sub(placed(l), bias), base);
  return {base, d, want, j == kRoot ? 0.0f : std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z)};
}

double FusedError(const FusionUse& u, const AxisWeights& w) {
  return Distance({u.base.x + w.x * u.d.x, u.base.y + w.y * u.d.y, u.base.z + w.z * u.d.z}, u.want);
}

// The summed error of `uses` fused with w where their gap is within max_gap, unfused
// beyond it.
double GroupError(const std::vector<FusionUse>& uses, float max_gap, const AxisWeights& w) {
  double e = 0;
  for (const FusionUse& u : uses) e += u.gap <= max_gap ? FusedError(u, w) : Distance(u.base, u.want);
  return e;
}

// The grid weight, the same on every axis, with the lowest GroupError (ties: the
// lower); with per_axis, then each axis's own weight in turn (3 sweeps, a change only
// when it lowers the error). The error is left in *error.
AxisWeights BestWeights(const std::vector<FusionUse>& uses, float max_gap, bool per_axis, double* error) {
  AxisWeights best;
  *error = GroupError(uses, max_gap, best);
  for (int w = 1; w < kFusionSteps; ++w) {
    const double e = GroupError(uses, max_gap, AxisWeights::All(StepWeight(w)));
    if (e < *error) *error = e, best = AxisWeights::All(StepWeight(w));
  }
  if (!per_axis) return best;
  for (int sweep = 0; sweep < 3; ++sweep) {
    for (float AxisWeights::*axis : {&AxisWeights::x, &AxisWeights::y, &AxisWeights::z}) {
      for (int w = 0; w < kFusionSteps; ++w) {
        AxisWeights trial = best;
        trial.*axis = StepWeight(w);
        const double e = GroupError(uses, max_gap, trial);
        if (e < *error) *error = e, best = trial;
      }
    }
  }
  return best;
}

// The live skeleton's mean root-relative offset from the truth per joint, over the
// frames that have both.
std::array<Point3, kJointCount> LiveBias(const std::vector<StreamedSequence>& streams) {
  LiveOffsets bias;
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      if (f.frame->has_live && HasEveryJoint(f.frame->truth)) bias.Add(f.frame->live, f.frame->truth);
    }
  }
  return bias.Mean();
}

}  // namespace

JointFusion LearnFusion(const std::vector<StreamedSequence>& all, const PoseVariant& variant, bool use_bias,
                        bool per_axis) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, variant, &pooled);
  const std::array<Point3, kJointCount> bias = use_bias ? LiveBias(streams) : std::array<Point3, kJointCount>{};
  // uses[joint][class]; class 0 measured, 1 inferred.
  std::array<std::array<std::vector<FusionUse>, 2>, kJointCount> uses;
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& f : s.frames) {
      if (!f.frame->has_live || !HasEveryJoint(f.frame->truth)) continue;
      const Skeleton r = UnfusedPose(f, variant);  // its calibration applied
      const Skeleton l = FusionLive(f, variant, r);
      const Skeleton& t = f.frame->truth;
      for (size_t j = 0; j < kJointCount; ++j) {
        const float conf = l.joints[j].confidence;
        if (conf > 0) uses[j][conf >= 1.0f ? 0 : 1].push_back(UseOf(r, l, t, j, bias[j]));
      }
    }
  }
  JointFusion best;
  double best_total = -1;
  for (float gap : {100.0f, 150.0f, 200.0f, 250.0f, 300.0f, 400.0f, 1e6f}) {
    JointFusion f;
    f.max_gap_mm = gap;
    f.live_bias = bias;
    double total = 0;
    for (size_t j = 0; j < kJointCount; ++j) {
      for (int cls = 0; cls < 2; ++cls) {
        double error = 0;
        (cls == 0 ? f.measured : f.inferred)[j] = BestWeights(uses[j][static_cast<size_t>(cls)], gap, per_axis, &error);
        if (j != kRoot) total += error;
      }
    }
    if (best_total < 0 || total < best_total) best_total = total, best = f;
  }
  return best;
}

JointFusion LearnFusionForP(const std::vector<StreamedSequence>& all, const PoseVariant& variant,
                            const JointFusion& start) {
  std::vector<StreamedSequence> pooled;
  const std::vector<StreamedSequence>& streams = StreamsOf(all, variant, &pooled);
  constexpr int kSteps = kFusionSteps;
  constexpr double kThreshold = 150.0 * (kJointCount - 1);  // on a frame's sum of root-relative errors
  // Per (joint, class): the frames where that weight acts, with the joint's error per
  // step (the same weight on every axis) and, last, at the start's own weights.
  constexpr size_t kStart = kSteps;
  struct Use {
    size_t frame;
    std::array<float, kSteps + 1> e;
  };
  std::array<std::array<std::vector<Use>, 2>, kJointCount> uses;
  std::vector<double> sum;  // per frame: the sum of its root-relative joint errors at `start`
  JointFusion f = start;
  auto weight_of = [&](size_t j, int cls) -> AxisWeights& { return cls == 0 ? f.measured[j] : f.inferred[j]; };
  // The grid step of weights the same on every axis and on the grid, else kStart.
  auto step_of = [&](const AxisWeights& w) {
    for (size_t step = 0; step < kSteps; ++step) {
      const float a = StepWeight(static_cast<int>(step));
      if (w.x == a && w.y == a && w.z == a) return step;
    }
    return kStart;
  };
  for (const StreamedSequence& s : streams) {
    for (const StreamedFrame& fr : s.frames) {
      const Skeleton& t = fr.frame->truth;
      if (!HasEveryJoint(t)) continue;
      const Skeleton r = UnfusedPose(fr, variant);
      double frame_sum = 0;
      for (size_t j = 0; j < kJointCount; ++j) {
        if (j == kRoot) continue;
        const float conf = fr.frame->has_live ? fr.frame->live.joints[j].confidence : 0.0f;
        // Without a live joint, the live skeleton is the retrieved one: no difference.
        const FusionUse fused = conf > 0 ? UseOf(r, fr.frame->live, t, j, f.live_bias[j]) : UseOf(r, r, t, j, {});
        if (conf <= 0 || fused.gap > f.max_gap_mm) {
          frame_sum += Distance(fused.base, fused.want);
          continue;
        }
        const int cls = conf >= 1.0f ? 0 : 1;
        Use u{sum.size(), {}};
        for (int w = 0; w < kSteps; ++w) {
          u.e[static_cast<size_t>(w)] = static_cast<float>(FusedError(fused, AxisWeights::All(StepWeight(w))));
        }
        u.e[kStart] = static_cast<float>(FusedError(fused, weight_of(j, cls)));
        frame_sum += u.e[kStart];
        uses[j][static_cast<size_t>(cls)].push_back(u);
      }
      sum.push_back(frame_sum);
    }
  }
  long right = 0;
  double total = 0;
  for (double x : sum) right += x <= kThreshold, total += x;
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool changed = false;
    for (size_t j = 0; j < kJointCount; ++j) {
      for (int cls = 0; cls < 2; ++cls) {
        const std::vector<Use>& u = uses[j][static_cast<size_t>(cls)];
        const size_t now = step_of(weight_of(j, cls));
        size_t best = now;
        long best_right = right;
        double best_total = total;
        for (size_t w = 0; w < kSteps; ++w) {
          if (w == now) continue;
          long r = right;
          double tot = total;
          for (const Use& x : u) {
            const double before = sum[x.frame], after = before - x.e[now] + x.e[w];
            r += (after <= kThreshold) - (before <= kThreshold);
            tot += after - before;
          }
          if (r > best_right || (r == best_right && tot < best_total)) best = w, best_right = r, best_total = tot;
        }
        if (best == now) continue;
        for (const Use& x : u) sum[x.frame] += x.e[best] - x.e[now];
        right = best_right, total = best_total, changed = true;
        weight_of(j, cls) = AxisWeights::All(StepWeight(static_cast<int>(best)));
      }
    }
    if (!changed) break;
  }
  return f;
}

std::string FusionText(const JointFusion& f) {
  char buf[48];
  auto weights = [&buf](const std::array<AxisWeights, kJointCount>& w) {
    std::string text = "{{";
    for (size_t j = 0; j < kJointCount; ++j) {
      std::snprintf(buf, sizeof buf, "%s{%.1ff, %.1ff, %.1ff}", j ? ", " : "", static_cast<double>(w[j].x),
                    static_cast<double>(w[j].y), static_cast<double>(w[j].z));
      text += buf;
    }
    return text + "}}";
  };
  std::string out = "max_gap_mm " + std::to_string(static_cast<int>(f.max_gap_mm)) + "; measured " +
                    weights(f.measured) + "; inferred " + weights(f.inferred);
  out += "; live_bias {";
  auto mm = [](float x) { return std::round(x) == 0.0f ? 0.0 : static_cast<double>(x); };  // never "-0"
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3& b = f.live_bias[j];
    std::snprintf(buf, sizeof buf, "%s{%.0ff, %.0ff, %.0ff}", j ? ", " : "", mm(b.x), mm(b.y), mm(b.z));
    out += buf;
  }
  return out + "}";
}

}  // namespace depthcap::app
