#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "lib/pose/point_math.h"
#include "lib/pose/refine.h"
#include "lib/pose/silhouette.h"
#include "tests/support/posed_person.h"

using namespace depthcap;

namespace {

using namespace depthcap::testing;

const Intrinsics kK = kPersonK;

}  // namespace

TEST_CASE("the pose the camera sees costs least", "[pose][silhouette]") {
  const PersonView hanging = ViewOf(Standing()), raised = ViewOf(LeftArmRaised());
  REQUIRE(!hanging.empty());
  REQUIRE(!raised.empty());
  const float own = SilhouetteCost(Standing(), hanging, kK), own_raised = SilhouetteCost(LeftArmRaised(), raised, kK);
  CHECK(own < 10.0f);
  CHECK(own_raised < 10.0f);
  // An arm raised where the silhouette shows it hanging: its points lie outside.
  CHECK(SilhouetteCost(LeftArmRaised(), hanging, kK) > own + 20.0f);
  // An arm hanging where the silhouette shows it raised: the raised arm's pixels are
  // far from every bone.
  CHECK(SilhouetteCost(Standing(), raised, kK) > own_raised + 5.0f);
}

TEST_CASE("a limb in front of the surface the camera sees costs", "[pose][silhouette]") {
  const PersonView view = ViewOf(Standing());
  Skeleton punch = Standing();
  // The left hand 400 mm nearer the camera, in front of where the silhouette shows it.
  punch[Joint::kLeftHand].position.z -= 400.0f;
  punch[Joint::kLeftElbow].position.z -= 200.0f;
  CHECK(SilhouetteCost(punch, view, kK) > SilhouetteCost(Standing(), view, kK) + 5.0f);
  // Behind the surface (hidden by the body) costs nothing more.
  Skeleton hidden = Standing();
  hidden[Joint::kLeftHand].position.z += 400.0f;
  hidden[Joint::kLeftElbow].position.z += 200.0f;
  SilhouetteParams wide;
  wide.cover_radius_mm = 1000.0f;  // only the points' term
  CHECK(SilhouetteCost(hidden, view, kK, wide) <= SilhouetteCost(Standing(), view, kK, wide) + 0.5f);
}

std::vector<SilhouetteFit> FitsOf(const std::vector<Skeleton>& pool, const PersonView& view) {
  std::vector<SilhouetteFit> fits;
  for (const Skeleton& s : pool) fits.push_back(FitSilhouette(s, view, kK));
  return fits;
}

TEST_CASE("silhouette weights favour the agreeing candidate", "[pose][silhouette]") {
  const PersonView view = ViewOf(LeftArmRaised());
  const std::vector<Skeleton> pool{Standing(), LeftArmRaised()};
  const std::vector<JointWeights> w = SilhouetteWeights(FitsOf(pool, view), 25.0f);
  REQUIRE(w.size() == 2);
  for (size_t j = 0; j < kJointCount; ++j) {
    CHECK(w[1][j] == Approx(1.0f));
    CHECK(w[0][j] < 0.9f);
    CHECK(w[0][j] > 0.0f);
  }
  for (const JointWeights& c : SilhouetteWeights(FitsOf(pool, view), 0.0f)) {
    for (float x : c) CHECK(x == 1.0f);
  }
  CHECK(FitSilhouette(Standing(), PersonView{}, kK).total() == 0.0f);

  // RefinePose with the view moves the mean's left hand towards the raised one; the
  // fits computed beforehand give the same.
  PoseRecipe r;
  r.top_motions = 2;
  const float plain = RefinePose(pool, {}, nullptr, r, kK)[Joint::kLeftHand].position.y;
  r.silhouette = SilhouetteWeighting{25.0f, {}};
  const float weighted = RefinePose(pool, {}, nullptr, r, kK, nullptr, {&view})[Joint::kLeftHand].position.y;
  CHECK(plain == Approx((-250.0f + 740.0f) / 2));
  CHECK(weighted > plain + 20.0f);
  const std::vector<SilhouetteFit> fits = FitsOf(pool, view), none;
  CHECK(RefinePose(pool, {}, nullptr, r, kK, nullptr, {nullptr, &fits, &none})[Joint::kLeftHand].position.y ==
        weighted);
  CHECK(RefinePose(pool, {}, nullptr, r, kK)[Joint::kLeftHand].position.y == Approx(plain));  // no view: unchanged
}

TEST_CASE("the point term is the mean cost of the skeleton's points", "[pose][silhouette]") {
  const PersonView view = ViewOf(Standing());
  SilhouetteParams p;
  // The 14 joints but the torso, then 3 samples in each of the 16 bones.
  const std::vector<SilhouettePoint> points = SilhouettePoints(LeftArmRaised(), p);
  REQUIRE(points.size() == 14 + 16 * 3);
  CHECK(points[0].from == Joint::kHead);
  CHECK(points[0].to == Joint::kHead);
  CHECK(points[0].position.y == LeftArmRaised()[Joint::kHead].position.y);
  const SilhouettePoint& sample = points[14];  // the first of head to neck: 1/4 of the way
  CHECK(sample.from == Joint::kHead);
  CHECK(sample.to == Joint::kNeck);
  CHECK(sample.position.y == Approx(420 - (420 - 250) / 4.0));
  double sum = 0;
  for (const SilhouettePoint& q : points) sum += SilhouettePointCost(q.position, view, kK, p);
  const SilhouetteFit fit = FitSilhouette(LeftArmRaised(), view, kK, p);
  CHECK(fit.points == Approx(sum / static_cast<double>(points.size())));
  CHECK(fit.points > FitSilhouette(Standing(), view, kK, p).points + 10.0f);  // the raised arm's lie outside
  // Without the lower legs: no feet, no knee-to-foot samples.
  p.lower_legs = false;
  const std::vector<SilhouettePoint> upper = SilhouettePoints(LeftArmRaised(), p);
  CHECK(upper.size() == 12 + 14 * 3);
  for (const SilhouettePoint& q : upper) {
    CHECK(q.to != Joint::kLeftFoot);
    CHECK(q.to != Joint::kRightFoot);
  }
  // A point far to the side, or behind the camera, costs the cap.
  CHECK(SilhouettePointCost({2000, 0, 3000}, view, kK, p) == p.cap_mm);
  CHECK(SilhouettePointCost({0, 0, -1}, view, kK, p) == p.cap_mm);
}

// The cover term as its contract states it, every cell against every bone (the bones
// from SilhouettePoints' samples: one run of samples per bone, in order).
float BruteForceCover(const Skeleton& s, const PersonView& view, const SilhouetteParams& p) {
  SilhouetteParams one = p;
  one.bone_samples = 1, one.lower_legs = true;
  std::vector<std::pair<Point2, Point2>> bones;
  for (const SilhouettePoint& q : SilhouettePoints(s, one)) {
    if (q.from == q.to) continue;  // a joint, not a bone's sample
    const Point3 &a = s[q.from].position, &c = s[q.to].position;
    if (a.z > 0 && c.z > 0) bones.emplace_back(Project(kK, a), Project(kK, c));
  }
  if (bones.empty()) return p.cap_mm;
  double sum = 0;
  long n = 0;
  for (int cv = 0; cv < view.height; cv += p.cover_stride) {
    for (int cu = 0; cu < view.width; cu += p.cover_stride) {
      const uint16_t z = view.depth_mm[static_cast<size_t>(cv * view.width + cu)];
      if (z == 0) continue;
      const float pu = static_cast<float>((view.origin_u + cu) * view.step);
      const float pv = static_cast<float>((view.origin_v + cv) * view.step);
      float nearest2 = 1e18f;
      for (const auto& [a, b] : bones) {
        const float bx = b.u - a.u, by = b.v - a.v, len2 = bx * bx + by * by;
        const float px = pu - a.u, py = pv - a.v;
        const float t = len2 > 0 ? std::clamp((px * bx + py * by) / len2, 0.0f, 1.0f) : 0.0f;
        const float dx = px - t * bx, dy = py - t * by;
        nearest2 = std::min(nearest2, dx * dx + dy * dy);
      }
      const float mm = std::sqrt(nearest2) * static_cast<float>(z) / static_cast<float>(kK.fx);
      sum += std::min(p.cap_mm, std::max(0.0f, mm - p.cover_radius_mm)), ++n;
    }
  }
  return n ? static_cast<float>(sum / static_cast<double>(n)) : 0.0f;
}

TEST_CASE("the cover term equals every cell against every bone", "[pose][silhouette]") {
  uint32_t state = 12345;
  auto jitter = [&state](float range) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    return (static_cast<float>(state % 20001) / 10000.0f - 1.0f) * range;
  };
  const PersonView views[2] = {ViewOf(Standing()), ViewOf(LeftArmRaised())};
  float lowest = 1e9f, highest = 0;
  for (int trial = 0; trial < 120; ++trial) {
    Skeleton s = trial % 2 ? LeftArmRaised() : Standing();
    for (size_t j = 0; j < kJointCount; ++j) {
      Point3& q = s.joints[j].position;
      q.x += jitter(trial < 60 ? 80.0f : 400.0f), q.y += jitter(trial < 60 ? 80.0f : 400.0f);
      q.z += jitter(150.0f);
    }
    if (trial % 10 == 9) s[Joint::kLeftHand].position.z = -5.0f;  // a bone behind the camera is left out
    SilhouetteParams p;
    p.cover_stride = 1 + trial % 3;
    p.cover_radius_mm = trial % 4 == 0 ? 0.0f : 100.0f;
    const PersonView& view = views[trial % 3 == 0 ? 1 : 0];
    INFO("trial " << trial);
    const float cover = FitSilhouette(s, view, kK, p).cover;
    CHECK(cover == BruteForceCover(s, view, p));
    lowest = std::min(lowest, cover), highest = std::max(highest, cover);
  }
  CHECK(highest > lowest + 20.0f);  // poses near and far from the silhouette were compared
}

TEST_CASE("views have one cell per 1/160 of the frame's width", "[pose][silhouette]") {
  CHECK(ViewStepFor(320) == 2);
  CHECK(ViewStepFor(640) == 4);
  CHECK(ViewStepFor(160) == 1);
  const Scene scene = Render(Standing());
  const PersonView view = ViewPerson(scene.frame, scene.mask, ViewStepFor(320));
  CHECK(view.step == 2);
  // The crop is centred on the person: standing at x 0 (pixel column 160, cell 80),
  // from the top of the head (y 480 mm: row 75, cell 37) to under the feet (y -1060
  // mm: row 222, cell 111) at 3 m.
  CHECK(std::abs(view.origin_u + view.width / 2 - 80) <= 2);
  CHECK(std::abs(view.origin_v + view.height / 2 - 74) <= 2);
  CHECK(view.width < 160);
}

TEST_CASE("a person view round-trips through its cells", "[pose][silhouette]") {
  const PersonView view = ViewOf(Standing());
  const PersonCells cells = CellsOf(view);
  CHECK(cells.width < view.width);
  CHECK(cells.height < view.height);
  const PersonView back = ViewFromCells(2, cells.origin_u, cells.origin_v, cells.width, cells.height, cells.depth_mm);
  CHECK(back.origin_u == view.origin_u);
  CHECK(back.origin_v == view.origin_v);
  CHECK(back.depth_mm == view.depth_mm);
  CHECK(back.outside == view.outside);
  CHECK(SilhouetteCost(LeftArmRaised(), back, kK) == SilhouetteCost(LeftArmRaised(), view, kK));
}

TEST_CASE("no person, or a pose off the crop, is handled", "[pose][silhouette]") {
  const Scene empty = Render(Standing());
  const Mask none(320, 240);
  const PersonView nobody = ViewPerson(empty.frame, none, 2);
  CHECK(nobody.empty());
  CHECK(SilhouetteCost(Standing(), nobody, kK) == 0.0f);
  CHECK(ViewFromCells(2, 0, 0, 3, 3, {1, 2}).empty());  // wrong cell count
  const Scene scene = Render(Standing());
  CHECK(!ViewPerson(scene.frame, scene.mask, 2).empty());
  CHECK(ViewPerson(scene.frame, Mask(160, 120), 2).empty());  // a mask of another size
  // Every point 2 m to the side: each costs the cap; the person's cells are far from
  // every bone, so they cost the cap too.
  const PersonView view = ViewOf(Standing());
  Skeleton away = Standing();
  for (JointState& j : away.joints) j.position.x += 2000.0f;
  const SilhouetteParams p;
  CHECK(SilhouetteCost(away, view, kK, p) == Approx(2 * p.cap_mm).epsilon(0.02));
  Skeleton behind_camera = Standing();
  for (JointState& j : behind_camera.joints) j.position.z = -1.0f;
  CHECK(SilhouetteCost(behind_camera, view, kK, p) == Approx(2 * p.cap_mm));
  Skeleton broken = Standing();
  broken[Joint::kLeftHand].position.z = std::nanf("");
  CHECK(std::isfinite(SilhouetteCost(broken, view, kK, p)));
}

TEST_CASE("RoundToInt rounds as std::lround does", "[pose][silhouette]") {
  // Halves of both signs, their float neighbours, values near 2^23 (where floats are
  // whole) and 2^30 (where the library takes over), and random bit patterns.
  std::vector<float> values = {0.0f,       -0.0f,         0.5f,           -0.5f,         1.5f,
                               -1.5f,      2.5f,          -2.5f,          8388607.5f,    -8388607.5f,
                               8388608.0f, 1073741760.0f, -1073741760.0f, 1073741824.0f, -1073741824.0f};
  for (float h = 0.5f; h < 5000.0f; h += 1.0f) {
    for (const float f : {h, -h}) {
      values.push_back(f);
      values.push_back(std::nextafter(f, 0.0f));
      values.push_back(std::nextafter(f, 2 * f));
    }
  }
  uint32_t state = 12345u;
  for (int i = 0; i < 20000; ++i) {
    state ^= state << 13, state ^= state >> 17, state ^= state << 5;
    const uint32_t bits = (state & 0x807FFFFFu) | (static_cast<uint32_t>(100 + state % 58) << 23);  // |f| < 2^31
    float f;
    std::memcpy(&f, &bits, sizeof f);
    values.push_back(f);
  }
  for (const float f : values) {
    INFO(f);
    REQUIRE(pose_math::RoundToInt(f) == static_cast<int>(std::lround(f)));
  }
}

TEST_CASE("CandidateFits gives every candidate its own fit, repeated ones included", "[pose][silhouette]") {
  const PersonView view = ViewOf(Standing());
  REQUIRE(!view.empty());
  Skeleton shifted = Standing();
  for (JointState& j : shifted.joints) j.position.x += 60.0f;
  // The same frames among the top motions and the nearest frames, as retrieval gives.
  const std::vector<Skeleton> top = {Standing(), LeftArmRaised(), shifted};
  const std::vector<Skeleton> nearest = {LeftArmRaised(), shifted, Standing(), LeftArmRaised()};
  SilhouetteEvidence evidence;
  evidence.view = &view;
  const SilhouetteParams params;
  const std::vector<SilhouetteFit> fits = CandidateFits(evidence, top, top.size(), nearest, nearest.size(), params, kK);
  REQUIRE(fits.size() == top.size() + nearest.size());
  for (size_t i = 0; i < fits.size(); ++i) {
    const Skeleton& s = i < top.size() ? top[i] : nearest[i - top.size()];
    const SilhouetteFit own = FitSilhouette(s, view, kK, params);
    INFO("candidate " << i);
    CHECK(fits[i].points == own.points);
    CHECK(fits[i].cover == own.cover);
  }
  CHECK(fits[0].total() < fits[1].total());  // the pose the camera sees fits best
}
