#include "lib/forest/estimate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "lib/fixed/fixed.h"

namespace depthcap::forest {
namespace {

using fixed::RoundingDivide;
using fixed::RoundingShiftRight;

struct WeightedVote {
  IntPoint3 p;
  uint32_t w = 0;
};

int64_t Dist2(const IntPoint3& a, const IntPoint3& b) {
  const int64_t dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// The weighted mean of the votes within `radius` of `at` (all when radius is 0) and
// their total weight; false when no vote is that near.
bool WindowMean(const std::vector<WeightedVote>& votes, const IntPoint3& at, int32_t radius, IntPoint3* out,
                int64_t* weight) {
  const int64_t r2 = int64_t{radius} * radius;
  int64_t sx = 0, sy = 0, sz = 0, sw = 0;
  for (const WeightedVote& v : votes) {
    if (radius > 0 && Dist2(v.p, at) > r2) continue;
    sx += int64_t{v.p.x} * v.w, sy += int64_t{v.p.y} * v.w, sz += int64_t{v.p.z} * v.w;
    sw += v.w;
  }
  if (sw == 0) return false;
  *out = {static_cast<int32_t>(RoundingDivide(sx, sw)), static_cast<int32_t>(RoundingDivide(sy, sw)),
          static_cast<int32_t>(RoundingDivide(sz, sw))};
  *weight = sw;
  return true;
}

// A hash grid of cube cells, reused across joints and frames' calls: only the
// slots a gathering used are cleared after it.
class CellGrid {
 public:
  // The votes gathered per cube cell of edge 2^cell_bits mm (a grid from the camera's
  // origin) into *out: each cell's weighted mean and total weight, in the order of
  // their first vote; returns the index of the cell with the most weight (the first
  // on a tie). REQUIRES: votes not empty.
  size_t Gather(const std::vector<WeightedVote>& votes, int cell_bits, std::vector<WeightedVote>* out) {
    size_t size = table_.size() < 64 ? 64 : table_.size();
    while (size < 2 * votes.size()) size *= 2;
    if (size != table_.size()) table_.assign(size, Slot{});
    used_.clear();
    for (const WeightedVote& v : votes) {
      const uint64_t cx = static_cast<uint64_t>((v.p.x >> cell_bits) + (1 << 20)) & 0x1FFFFF;
      const uint64_t cy = static_cast<uint64_t>((v.p.y >> cell_bits) + (1 << 20)) & 0x1FFFFF;
      const uint64_t cz = static_cast<uint64_t>((v.p.z >> cell_bits) + (1 << 20)) & 0x1FFFFF;
      const uint64_t key = (cx << 42 | cy << 21 | cz) + 1;
      size_t h = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 40) & (size - 1);
      while (table_[h].key != 0 && table_[h].key != key) h = (h + 1) & (size - 1);
      Slot& s = table_[h];
      if (s.key == 0) {
        s.key = key;
        used_.push_back(static_cast<uint32_t>(h));
      }
      s.w += v.w, s.sx += int64_t{v.p.x} * v.w, s.sy += int64_t{v.p.y} * v.w, s.sz += int64_t{v.p.z} * v.w;
    }
    out->resize(used_.size());
    size_t densest = 0;
    for (size_t i = 0; i < used_.size(); ++i) {
      Slot& s = table_[used_[i]];
      (*out)[i] = {{static_cast<int32_t>(RoundingDivide(s.sx, s.w)), static_cast<int32_t>(RoundingDivide(s.sy, s.w)),
                    static_cast<int32_t>(RoundingDivide(s.sz, s.w))},
                   static_cast<uint32_t>(s.w)};
      if ((*out)[i].w > (*out)[densest].w) densest = i;
      s = Slot{};
    }
    return densest;
  }

 private:
  struct Slot {
    uint64_t key = 0;  // 0 = empty; else the cell's packed coordinates + 1
    int64_t w = 0, sx = 0, sy = 0, sz = 0;
  };
  std::vector<Slot> table_;
  std::vector<uint32_t> used_;  // slots in the order of their first vote
};

// A mean-shift mode and the vote weight within its last window.
struct Mode {
  IntPoint3 p;
  int64_t support = 0;
};

// The indices of the `n` cells of most weight, most first (the earlier on a tie).
int TopCells(const std::vector<WeightedVote>& cells, int n, std::array<size_t, kMaxCandidates>* out) {
  int k = 0;
  for (; k < n && k < static_cast<int>(cells.size()); ++k) {
    size_t best = cells.size();
    for (size_t i = 0; i < cells.size(); ++i) {
      bool taken = false;
      for (int t = 0; t < k; ++t) taken = taken || (*out)[static_cast<size_t>(t)] == i;
      if (!taken && (best == cells.size() || cells[i].w > cells[best].w)) best = i;
    }
    (*out)[static_cast<size_t>(k)] = best;
  }
  return k;
}

// The joint's modes: mean shift with shrinking flat windows over its votes (gathered
// into small cells first, when asked), from each start (the seed cells of most weight,
// or the weighted mean of all votes; `candidates` of them). Returns how many modes
// were written.
int Modes(const std::vector<WeightedVote>& raw, const EstimatorOptions& o, int candidates, CellGrid* grid,
          std::vector<WeightedVote>* gathered, std::vector<WeightedVote>* seeds,
          std::array<Mode, kMaxCandidates>* out) {
  if (raw.empty()) return 0;
  if (o.gather_cell_bits > 0) grid->Gather(raw, o.gather_cell_bits, gathered);
  const std::vector<WeightedVote>& votes = o.gather_cell_bits > 0 ? *gathered : raw;
  std::array<Mode, kMaxCandidates> starts;
  int n = 1;
  if (o.seed_cell_bits > 0) {
    const size_t densest = grid->Gather(votes, o.seed_cell_bits, seeds);
    std::array<size_t, kMaxCandidates> top{densest};
    const int want = std::clamp(candidates, 1, kMaxCandidates);
    n = want == 1 ? 1 : TopCells(*seeds, want, &top);
    for (int k = 0; k < n; ++k)
      starts[static_cast<size_t>(k)] = {(*seeds)[top[static_cast<size_t>(k)]].p,
                                        (*seeds)[top[static_cast<size_t>(k)]].w};
  } else if (!WindowMean(votes, IntPoint3{}, 0, &starts[0].p, &starts[0].support)) {
    return 0;
  }
  for (int k = 0; k < n; ++k) {
    Mode m = starts[static_cast<size_t>(k)];
    for (int32_t r : o.windows_mm) {
      if (r <= 0) break;
      Mode next;
      if (!WindowMean(votes, m.p, r, &next.p, &next.support)) break;
      m = next;
    }
    (*out)[static_cast<size_t>(k)] = m;
  }
  return n;
}

// The mode of most support (the first on a tie) among those within `bound` mm of
// `parent` (all when there is no parent); when none is that near, the best-supported
// one pulled along the line from the parent to `bound`.
IntPoint3 ChooseMode(const std::array<Mode, kMaxCandidates>& modes, int n, const IntPoint3* parent, int32_t bound) {
  const int64_t b2 = int64_t{bound} * bound;
  int best = 0, best_near = -1;
  for (int k = 0; k < n; ++k) {
    const Mode& m = modes[static_cast<size_t>(k)];
    if (m.support > modes[static_cast<size_t>(best)].support) best = k;
    if (parent != nullptr && Dist2(m.p, *parent) <= b2 &&
        (best_near < 0 || m.support > modes[static_cast<size_t>(best_near)].support))
      best_near = k;
  }
  if (parent == nullptr) return modes[static_cast<size_t>(best)].p;
  if (best_near >= 0) return modes[static_cast<size_t>(best_near)].p;
  const IntPoint3 p = modes[static_cast<size_t>(best)].p;
  const int64_t d = static_cast<int64_t>(fixed::IntegerSqrt(static_cast<uint64_t>(Dist2(p, *parent))));
  if (d <= bound) return p;  // the square root rounds down: already at the bound
  const auto pull = [&](int32_t from, int32_t to) {
    return static_cast<int32_t>(from + RoundingDivide(int64_t{to - from} * bound, d));
  };
  return {pull(parent->x, p.x), pull(parent->y, p.y), pull(parent->z, p.z)};
}

// Multiplies the support of each of the n modes within `radius` of a front point by
// `factor`.
void FavourFrontModes(const std::vector<IntPoint3>& front, int32_t radius, int32_t factor,
                      std::array<Mode, kMaxCandidates>* modes, int n) {
  const int64_t r2 = int64_t{radius} * radius;
  for (int k = 0; k < n; ++k) {
    Mode& m = (*modes)[static_cast<size_t>(k)];
    const bool near = std::any_of(front.begin(), front.end(), [&](const IntPoint3& f) { return Dist2(m.p, f) <= r2; });
    if (near) m.support *= factor;
  }
}

JointState ToJoint(const IntPoint3& p, const Intrinsics& k, float confidence) {
  JointState j;
  j.position = {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)};
  if (p.z > 0) j.pixel = Project(k, j.position);
  j.confidence = confidence;
  return j;
}

}  // namespace

FixedCamera::FixedCamera(const Intrinsics& k)
    : cx_q8(std::llround(k.cx * 256.0)),
      cy_q8(std::llround(k.cy * 256.0)),
      inv_fx_q24(std::llround(16777216.0 / k.fx)),
      inv_fy_q24(std::llround(16777216.0 / k.fy)) {}

IntPoint3 FixedCamera::Lift(int u, int v, int32_t z_mm) const {
  const int64_t x = RoundingShiftRight((int64_t{u} * 256 - cx_q8) * z_mm * inv_fx_q24, 32);
  const int64_t y = RoundingShiftRight((cy_q8 - int64_t{v} * 256) * z_mm * inv_fy_q24, 32);
  return {static_cast<int32_t>(x), static_cast<int32_t>(y), z_mm};
}

EstimatorOptions InferenceOptions(int inference) {
  EstimatorOptions o;
  if (inference < 3) o.front.points = 0;
  return o;
}

Joint BoneParent(Joint j) {
  switch (j) {
    case Joint::kHead: return Joint::kHead;
    case Joint::kNeck: return Joint::kNeck;
    case Joint::kTorso: return Joint::kTorso;
    case Joint::kLeftShoulder: return Joint::kNeck;
    case Joint::kLeftElbow: return Joint::kLeftShoulder;
    case Joint::kLeftHand: return Joint::kLeftElbow;
    case Joint::kRightShoulder: return Joint::kNeck;
    case Joint::kRightElbow: return Joint::kRightShoulder;
    case Joint::kRightHand: return Joint::kRightElbow;
    case Joint::kLeftHip: return Joint::kTorso;
    case Joint::kLeftKnee: return Joint::kLeftHip;
    case Joint::kLeftFoot: return Joint::kLeftKnee;
    case Joint::kRightHip: return Joint::kTorso;
    case Joint::kRightKnee: return Joint::kRightHip;
    case Joint::kRightFoot: return Joint::kRightKnee;
  }
  return j;
}

std::vector<IntPoint3> FrontPoints(const std::vector<IntPoint3>& points, const IntPoint3& torso, const FrontCue& cue) {
  const int64_t sep2 = int64_t{cue.separation_mm} * cue.separation_mm;
  const int64_t deepest = int64_t{torso.z} - cue.min_ahead_mm;
  std::vector<IntPoint3> front;
  while (static_cast<int>(front.size()) < cue.points) {
    const IntPoint3* best = nullptr;
    for (const IntPoint3& p : points) {
      if (p.z > deepest || (best != nullptr && p.z >= best->z)) continue;
      const bool apart =
          std::none_of(front.begin(), front.end(), [&](const IntPoint3& f) { return Dist2(p, f) <= sep2; });
      if (apart) best = &p;
    }
    if (best == nullptr) break;
    front.push_back(*best);
  }
  return front;
}

int VoteStride(long pixels, int target) {
  if (target < 1) target = 1;
  int s = 1;
  while (pixels > static_cast<long>(target) * s * s) ++s;
  return s;
}

Result<Skeleton> EstimateSkeleton(const Forest& forest, const DepthFrame& frame, const Mask& mask,
                                  const EstimatorOptions& options, EstimateStats* stats) {
  if (mask.width != frame.width || mask.height != frame.height)
    return Status::InvalidArgument("forest estimator: the mask's size differs from the frame's");
  const DepthPatch patch(frame, mask);
  if (patch.empty()) return Status::NotFound("forest estimator: no person pixel with a depth");
  const int stride = VoteStride(patch.person_pixels(), options.target_pixels);
  const FixedCamera cam(frame.intrinsics);
  std::array<int64_t, kJointCount> r2;
  for (size_t j = 0; j < kJointCount; ++j) {
    const int64_t r = options.joint_vote_radius_mm[j] > 0 ? options.joint_vote_radius_mm[j] : options.vote_radius_mm;
    r2[j] = r * r;
  }
  const size_t voters = static_cast<size_t>(patch.person_pixels() / (stride * stride) + 1);
  const bool front_cue = options.front.points > 0;
  std::vector<IntPoint3> lifted;  // the voting pixels' points, for the front cue only
  if (front_cue) lifted.reserve(voters);
  std::array<std::vector<WeightedVote>, kJointCount> votes;
  for (std::vector<WeightedVote>& v : votes) v.reserve(voters * forest.trees.size());
  int64_t mx = 0, my = 0, mz = 0;
  int pixels = 0;
  long kept = 0;
  const int u_begin = (patch.x0() + stride - 1) / stride * stride,
            v_begin = (patch.y0() + stride - 1) / stride * stride;
  for (int v = v_begin; v < patch.y0() + patch.height(); v += stride) {
    for (int u = u_begin; u < patch.x0() + patch.width(); u += stride) {
      const uint16_t d = patch.At(u - patch.x0(), v - patch.y0());
      if (d == 0) continue;
      const IntPoint3 p = cam.Lift(u, v, d);
      mx += p.x, my += p.y, mz += p.z;
      ++pixels;
      if (front_cue) lifted.push_back(p);
      const ProbeOrigin origin{u, v, d, DepthReciprocal(d)};
      for (const Tree& tree : forest.trees) {
        const uint32_t leaf = forest.Leaf(tree, patch, origin);
        const Vote* vote = tree.votes.data() + tree.leaf_begin[leaf];
        const Vote* end = tree.votes.data() + tree.leaf_begin[leaf + 1];
        for (; vote < end; ++vote) {
          const Vote& o = *vote;
          if (int64_t{o.dx} * o.dx + int64_t{o.dy} * o.dy + int64_t{o.dz} * o.dz > r2[o.joint]) continue;
          votes[o.joint].push_back({{p.x + o.dx, p.y + o.dy, p.z + o.dz}, o.weight});
          ++kept;
        }
      }
    }
  }
  if (pixels == 0) return Status::NotFound("forest estimator: no person pixel on the vote stride");
  const IntPoint3 mean{static_cast<int32_t>(RoundingDivide(mx, pixels)),
                       static_cast<int32_t>(RoundingDivide(my, pixels)),
                       static_cast<int32_t>(RoundingDivide(mz, pixels))};
  Skeleton s;
  CellGrid grid;
  std::vector<WeightedVote> gathered, seeds;
  std::array<IntPoint3, kJointCount> placed;
  std::array<bool, kJointCount> found{};
  std::array<Mode, kMaxCandidates> modes;
  const size_t torso = static_cast<size_t>(Joint::kTorso);
  std::optional<std::vector<IntPoint3>> front;  // found when a joint first needs them
  for (size_t j = 0; j < kJointCount; ++j) {
    const size_t parent = static_cast<size_t>(BoneParent(static_cast<Joint>(j)));
    const bool bounded = parent != j && found[parent] && options.max_bone_mm[j] > 0;
    const int n = Modes(votes[j], options, bounded ? options.candidates : 1, &grid, &gathered, &seeds, &modes);
    if (bounded && options.front.joints[j] && front_cue && found[torso]) {
      if (!front) front = FrontPoints(lifted, placed[torso], options.front);
      FavourFrontModes(*front, options.front.radius_mm, options.front.support_factor, &modes, n);
    }
    found[j] = n > 0;
    if (found[j]) placed[j] = ChooseMode(modes, n, bounded ? &placed[parent] : nullptr, options.max_bone_mm[j]);
    s.joints[j] = ToJoint(found[j] ? placed[j] : mean, frame.intrinsics, found[j] ? 1.0f : 0.0f);
  }
  if (stats != nullptr) *stats = {stride, pixels, kept};
  return s;
}

}  // namespace depthcap::forest
