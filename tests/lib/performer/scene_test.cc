// Scenes of several performers and their rendering: exact truth per person.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"

namespace depthcap {
namespace {

constexpr int kW = 160, kH = 120;

Scene MustScene(int people, const std::string& layout, uint32_t seed = 1) {
  SceneOptions o;
  o.people = people;
  o.layout = layout;
  o.seed = seed;
  Result<Scene> s = MakeScene(o, *ProceduralMotion("high_wave"));
  REQUIRE(s.ok());
  return *s;
}

size_t Count(const std::vector<uint8_t>& v, uint8_t value) {
  return static_cast<size_t>(std::count(v.begin(), v.end(), value));
}

TEST_CASE("one person is exactly the single-performer setup", "[performer][scene]") {
  const MotionClip m = *ProceduralMotion("squat");
  SceneOptions o;
  o.distance_mm = 3000;
  const Scene s = *MakeScene(o, m);
  CHECK(s.layout == "side-by-side");
  REQUIRE(s.people.size() == 1);
  CHECK(s.loop_s == m.duration_s);
  for (double t : {0.0, 0.4, 1.7, 5.2}) {
    const std::vector<PerformerInstance> at = SceneAt(s, t);
    REQUIRE(at.size() == 1);
    CHECK(at[0].where.x_mm == 0);
    CHECK(at[0].where.z_mm == 3000);
    CHECK(at[0].where.facing_deg == 0);
    const Pose expected = SampleMotion(m, t);
    for (size_t j = 0; j < kJointCount; ++j) {
      CHECK(at[0].pose.joints[j].x == expected.joints[j].x);
      CHECK(at[0].pose.joints[j].y == expected.joints[j].y);
      CHECK(at[0].pose.joints[j].z == expected.joints[j].z);
    }
  }
  const RoomSpec room = SceneRoom(s, 9), expected = RandomRoom(9, 0, 3000);
  CHECK(room.back_wall_mm == expected.back_wall_mm);
  CHECK(room.boxes.size() == expected.boxes.size());
}

TEST_CASE("scene options out of range are refused with the reason", "[performer][scene]") {
  const auto error = [](int people, const std::string& layout) {
    SceneOptions o;
    o.people = people;
    o.layout = layout;
    Result<Scene> s = MakeScene(o, *ProceduralMotion("idle"));
    REQUIRE_FALSE(s.ok());
    CHECK(s.status().code() == StatusCode::kInvalidArgument);
    return s.status().message();
  };
  CHECK_THAT(error(0, ""), Catch::Contains("1 to 4 people"));
  CHECK_THAT(error(5, ""), Catch::Contains("not 5"));
  CHECK_THAT(error(2, "queue"), Catch::Contains("unknown scene 'queue'"));
  CHECK_THAT(error(1, "crossing"), Catch::Contains("at least 2"));
  CHECK_THAT(error(2, "mixed"), Catch::Contains("at least 3"));
  CHECK(DefaultSceneLayout(2) == "crossing");
  CHECK(DefaultSceneLayout(3) == "mixed");
}

TEST_CASE("a scene is drawn from its seed and loops without a jump", "[performer][scene]") {
  const Scene a = MustScene(4, "mixed", 5), b = MustScene(4, "mixed", 5), c = MustScene(4, "mixed", 6);
  bool differs = false;
  for (size_t i = 1; i < 4; ++i) {
    CHECK(a.people[i].motion.name == b.people[i].motion.name);
    CHECK(a.people[i].motion_offset_s == b.people[i].motion_offset_s);
    CHECK(a.people[i].motion.body.height_mm >= 1550);
    CHECK(a.people[i].motion.body.height_mm <= 1900);
    differs = differs || a.people[i].motion.name != c.people[i].motion.name ||
              a.people[i].motion_offset_s != c.people[i].motion_offset_s;
  }
  CHECK(differs);
  CHECK(a.people[0].motion.name == "high_wave");  // person 0 is the one given
  const std::vector<PerformerInstance> start = SceneAt(a, 0), end = SceneAt(a, a.loop_s);
  for (size_t i = 0; i < 4; ++i) {
    CHECK(std::abs(start[i].where.x_mm - end[i].where.x_mm) < 1e-6);
    for (size_t j = 0; j < kJointCount; ++j) {
      CHECK(std::abs(start[i].pose.joints[j].x - end[i].pose.joints[j].x) < 1.0f);
      CHECK(std::abs(start[i].pose.joints[j].y - end[i].pose.joints[j].y) < 1.0f);
    }
  }
}

TEST_CASE("everyone of every layout stays in view and keeps clear of the furniture", "[performer][scene]") {
  for (int n = 1; n <= kMaxScenePeople; ++n) {
    for (const std::string& layout : SceneLayoutNames()) {
      SceneOptions o;
      o.people = n;
      o.layout = layout;
      Result<Scene> s = MakeScene(o, *ProceduralMotion("idle"));
      if (!s.ok()) continue;  // too few people for the layout
      INFO(n << " " << layout);
      const RoomSpec room = SceneRoom(*s, 3);
      const PerformerRenderer renderer(room, kW, kH);
      for (int step = 0; step < 8; ++step) {
        const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(*s, s->loop_s * step / 8), 1, false);
        for (const Skeleton& truth : f.truth) {
          const Point2 px = truth[Joint::kTorso].pixel;
          CHECK(px.u > 0);
          CHECK(px.u < kW);
          CHECK(px.v > 0);
          CHECK(px.v < kH);
        }
        if (n == 1) continue;  // one person: RandomRoom as it always was
        for (const PerformerInstance& p : SceneAt(*s, s->loop_s * step / 8)) {
          for (const RoomBox& b : room.boxes) {
            const double dx = std::max(0.0, std::abs(p.where.x_mm - b.center_x_mm) - b.width_mm / 2.0);
            const double dz = std::max(0.0, std::abs(p.where.z_mm - b.center_z_mm) - b.depth_mm / 2.0);
            CHECK(std::hypot(dx, dz) >= 400);
          }
        }
      }
      for (const ScenePerson& p : s->people) CHECK(p.path.start.z_mm + 1000 <= room.back_wall_mm);
    }
  }
}

TEST_CASE("N people give N distinct truths and disjoint visible masks", "[performer][scene]") {
  for (int n = 1; n <= kMaxScenePeople; ++n) {
    INFO(n);
    const Scene s = MustScene(n, "side-by-side");
    const PerformerRenderer renderer(SceneRoom(s, 2), kW, kH);
    const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(s, 0.5), 11);
    REQUIRE(f.truth.size() == static_cast<size_t>(n));
    REQUIRE(f.visible.size() == static_cast<size_t>(n));
    REQUIRE(f.person_index.size() == static_cast<size_t>(kW * kH));
    for (int a = 0; a < n; ++a) {
      CHECK(f.visible[a].count() > 100);  // side by side: everyone is seen
      CHECK(f.visible[a].count() == Count(f.person_index, static_cast<uint8_t>(a + 1)));
      for (int b = a + 1; b < n; ++b) {
        const Point3 ta = f.truth[a][Joint::kTorso].position, tb = f.truth[b][Joint::kTorso].position;
        CHECK(std::hypot(ta.x - tb.x, ta.z - tb.z) > 300);
        for (size_t i = 0; i < f.visible[a].data.size(); ++i)
          REQUIRE_FALSE(f.visible[a].data[i] & f.visible[b].data[i]);
      }
    }
    for (size_t i = 0; i < f.person_index.size(); ++i) REQUIRE(f.person_index[i] <= n);
  }
}

TEST_CASE("where two people overlap the nearer one's surface is drawn", "[performer][scene]") {
  const Scene s = MustScene(2, "passing");
  const PerformerRenderer renderer(SceneRoom(s, 4), kW, kH);
  const std::vector<PerformerInstance> people = SceneAt(s, s.loop_s / 4);  // the passer in the middle
  const MultiPerformerFrame both = renderer.RenderPeople(people, 1, false);
  const MultiPerformerFrame back = renderer.RenderPeople({people[0]}, 1, false);
  const MultiPerformerFrame front = renderer.RenderPeople({people[1]}, 1, false);
  size_t overlap = 0;
  for (size_t i = 0; i < both.frame.depth_mm.size(); ++i) {
    if (!back.visible[0].data[i] || !front.visible[0].data[i]) continue;
    ++overlap;
    const uint16_t zb = back.frame.depth_mm[i], zf = front.frame.depth_mm[i];
    REQUIRE(both.frame.depth_mm[i] == std::min(zb, zf));
    REQUIRE(both.person_index[i] == (zf < zb ? 2 : 1));
  }
  CHECK(overlap > 200);
  // The passer walks 0.9 m in front: in the overlap it is the passer that is seen.
  CHECK(both.visible[0].count() + overlap / 2 < back.visible[0].count());
}

TEST_CASE("the person passed is seen less while the other passes in front", "[performer][scene]") {
  const Scene s = MustScene(2, "passing");
  const PerformerRenderer renderer(SceneRoom(s, 1), kW, kH);
  const auto seen = [&](double phase) {
    return renderer.RenderPeople(SceneAt(s, phase * s.loop_s), 1, false).visible[0].count();
  };
  const size_t aside = seen(0.0), in_front = seen(0.25), other_side = seen(0.5);
  CHECK(in_front * 2 < aside);
  CHECK(in_front * 2 < other_side);
  CHECK(in_front > 0);  // hidden in part only: a raised arm, a shoulder shows
}

TEST_CASE("the two people of a crossing swap sides over the loop", "[performer][scene]") {
  for (const std::string& layout : {std::string("crossing"), std::string("mixed")}) {
    INFO(layout);
    const Scene s = MustScene(layout == "mixed" ? 3 : 2, layout);
    const PerformerRenderer renderer(SceneRoom(s, 1), kW, kH);
    const auto order = [&](double phase) {
      const MultiPerformerFrame f = renderer.RenderPeople(SceneAt(s, phase * s.loop_s), 1, false);
      return f.truth[0][Joint::kTorso].position.x - f.truth[1][Joint::kTorso].position.x;
    };
    CHECK(order(0.0) < -500);
    CHECK(order(0.5) > 500);
    CHECK(order(0.99) < -400);
    // Person 1 walks behind person 0.
    CHECK(SceneAt(s, 0)[1].where.z_mm > SceneAt(s, 0)[0].where.z_mm + 500);
  }
}

TEST_CASE("one person through RenderPeople is Render", "[performer][scene]") {
  const Scene s = MustScene(1, "");
  const PerformerRenderer renderer(SceneRoom(s, 1), kW, kH);
  const PerformerInstance p = SceneAt(s, 1.1)[0];
  const PerformerFrame one = renderer.Render(p.shape, p.pose, p.where, 8);
  const MultiPerformerFrame many = renderer.RenderPeople({p}, 8);
  CHECK(one.frame.depth_mm == many.frame.depth_mm);
  CHECK(one.mask.data == many.visible[0].data);
  CHECK(one.mask.count() == Count(many.person_index, 1));
}

}  // namespace
}  // namespace depthcap
