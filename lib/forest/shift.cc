#include "lib/forest/shift.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "lib/fixed/fixed.h"

namespace depthcap::forest {
namespace {

using Placed = std::optional<std::array<IntPoint3, kJointCount>>;  // none: no skeleton

// Frame i's joints as `forest` places them, unshifted (every joint's confidence is
// counted: one not found is not placed).
Placed PlaceFrame(const Forest& forest, const TrainingSet& set, uint32_t i, const EstimatorOptions& options,
                  std::array<bool, kJointCount>* found) {
  const Result<Skeleton> s = EstimateSkeleton(forest, set.patch(i), set.intrinsics(i), options);
  if (!s.ok()) return std::nullopt;
  std::array<IntPoint3, kJointCount> out;
  for (size_t j = 0; j < kJointCount; ++j) {
    const JointState& js = s->joints[j];
    (*found)[j] = js.confidence > 0;
    out[j] = {static_cast<int32_t>(std::lround(js.position.x)), static_cast<int32_t>(std::lround(js.position.y)),
              static_cast<int32_t>(std::lround(js.position.z))};
  }
  return out;
}

double Distance(const IntPoint3& a, const IntPoint3& b) {
  const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

int16_t ClampShift(int64_t v) { return static_cast<int16_t>(std::clamp<int64_t>(v, -kMaxShiftMm, kMaxShiftMm)); }

}  // namespace

Result<std::array<JointShift, kJointCount>> LearnJointShift(const Forest& forest, const TrainingSet& set,
                                                            const EstimatorOptions& options, int threads,
                                                            ShiftStats* stats, const ShiftProgress& progress) {
  if (set.frames() == 0) return Status::InvalidArgument("joint shift: no training frames");
  if (threads < 1) return Status::InvalidArgument("joint shift: threads must be at least 1");
  const size_t n = set.frames();
  std::vector<Placed> placed(n);
  std::vector<std::array<bool, kJointCount>> found(n);
  std::mutex mutex;
  size_t done = 0;
  auto work = [&](size_t first) {
    for (size_t i = first; i < n; i += static_cast<size_t>(threads)) {
      placed[i] = PlaceFrame(forest, set, static_cast<uint32_t>(i), options, &found[i]);
      if (!progress) continue;
      std::lock_guard<std::mutex> lock(mutex);
      progress(++done, n);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, static_cast<size_t>(t));
  work(0);
  for (std::thread& t : pool) t.join();

  std::array<std::array<int64_t, 3>, kJointCount> sum{};
  std::array<int64_t, kJointCount> count{};
  for (size_t i = 0; i < n; ++i) {
    if (!placed[i]) continue;
    for (size_t j = 0; j < kJointCount; ++j) {
      if (!found[i][j]) continue;
      const IntPoint3& t = set.truth(static_cast<uint32_t>(i))[j];
      const IntPoint3& e = (*placed[i])[j];
      sum[j][0] += t.x - e.x, sum[j][1] += t.y - e.y, sum[j][2] += t.z - e.z;
      ++count[j];
    }
  }
  std::array<JointShift, kJointCount> shift = forest.shift;
  for (size_t j = 0; j < kJointCount; ++j) {
    if (count[j] == 0) continue;
    const JointShift& old = forest.shift[j];
    shift[j] = {ClampShift(old.dx + fixed::RoundingDivide(sum[j][0], count[j])),
                ClampShift(old.dy + fixed::RoundingDivide(sum[j][1], count[j])),
                ClampShift(old.dz + fixed::RoundingDivide(sum[j][2], count[j]))};
  }
  if (stats != nullptr) {
    *stats = {};
    for (size_t i = 0; i < n; ++i) {
      if (!placed[i]) continue;
      ++stats->frames;
      for (size_t j = 0; j < kJointCount; ++j) {
        if (!found[i][j]) continue;
        const IntPoint3& t = set.truth(static_cast<uint32_t>(i))[j];
        const IntPoint3& e = (*placed[i])[j];
        const JointShift d{static_cast<int16_t>(shift[j].dx - forest.shift[j].dx),
                           static_cast<int16_t>(shift[j].dy - forest.shift[j].dy),
                           static_cast<int16_t>(shift[j].dz - forest.shift[j].dz)};
        stats->error_before_mm[j] += Distance(e, t);
        stats->error_after_mm[j] += Distance({e.x + d.dx, e.y + d.dy, e.z + d.dz}, t);
      }
    }
    for (size_t j = 0; j < kJointCount; ++j) {
      if (count[j] == 0) continue;
      stats->error_before_mm[j] /= static_cast<double>(count[j]);
      stats->error_after_mm[j] /= static_cast<double>(count[j]);
    }
  }
  return shift;
}

}  // namespace depthcap::forest
