#include "lib/performer/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace depthcap {
namespace {

constexpr double kCrossingDepthStepMm = 800;  // person 1 walks this much behind person 0
constexpr double kPassingDepthStepMm = 900;   // person 0 stands this much behind the passer
constexpr double kPathClearanceMm = 450;      // boxes this near a path are taken away

// A uniform number in [0, 1) for (seed, person, what): integer arithmetic only, so
// the same on every machine.
double Unit(uint32_t seed, size_t person, uint64_t what) {
  return FrameSeed(seed ^ 0x5CE4E5u, static_cast<uint64_t>(person) * 16 + what) / 4294967296.0;
}

double Lerp(double a, double b, double w) { return a + (b - a) * w; }

// Where someone stands: the direction x / z from the camera, and the depth behind the
// nearest person.
struct Spot {
  double slope = 0;
  double behind_mm = 0;
};

PersonPath Still(Spot s, double distance_mm) {
  const double z = distance_mm + s.behind_mm;
  PersonPath p;
  p.start = p.end = Placement{s.slope * z, z, 0};
  return p;
}

PersonPath Walk(double from_slope, double to_slope, double behind_mm, double distance_mm, double phase) {
  const double z = distance_mm + behind_mm;
  PersonPath p;
  p.start = Placement{from_slope * z, z, 0};
  p.end = Placement{to_slope * z, z, 0};
  p.phase = phase;
  return p;
}

// side-by-side: spots across the image at staggered depths, person 0 the nearest,
// the outer ones further back so that they stay in view.
PersonPath SideBySide(int index, int count, double distance_mm) {
  static constexpr Spot kSpots[kMaxScenePeople][kMaxScenePeople] = {
      {{0, 0}},
      {{-0.17, 0}, {0.17, 600}},
      {{0, 0}, {-0.34, 700}, {0.34, 350}},
      {{-0.13, 0}, {0.13, 700}, {-0.40, 1050}, {0.40, 350}},
  };
  return Still(kSpots[count - 1][index], distance_mm);
}

// The ones who stand aside in crossing, passing and mixed: at the image's edges,
// behind the others.
PersonPath Aside(int index, double distance_mm, double behind_mm) {
  return Still({index % 2 == 0 ? 0.45 : -0.45, behind_mm}, distance_mm);
}

PersonPath PathFor(const std::string& layout, int index, int count, double d) {
  if (layout == "side-by-side") return SideBySide(index, count, d);
  if (layout == "crossing") {
    if (index == 0) return Walk(-0.22, 0.22, 0, d, 0);
    if (index == 1) return Walk(0.22, -0.22, kCrossingDepthStepMm, d, 0);
    return Aside(index, d, 1200);
  }
  if (layout == "passing") {
    if (index == 0) return Still({0, kPassingDepthStepMm}, d);
    if (index == 1) return Walk(-0.3, 0.3, 0, d, 0);
    return Aside(index, d, 1400);
  }
  // mixed: the crossing pair behind, the passer in front of them at loop phases 0 and
  // 0.5 (the pair meets at 0.25 and 0.75).
  if (index == 0) return Walk(-0.22, 0.22, 700, d, 0);
  if (index == 1) return Walk(0.22, -0.22, 700 + kCrossingDepthStepMm, d, 0);
  if (index == 2) return Walk(-0.3, 0.3, 0, d, 0.75);
  return Aside(index, d, 1100);
}

int MinimumPeople(const std::string& layout) {
  if (layout == "crossing" || layout == "passing") return 2;
  if (layout == "mixed") return 3;
  return 1;
}

// A whole number of motion loops per scene loop.
double MotionRate(double motion_s, double loop_s) {
  const double loops = std::max(1.0, std::round(loop_s / motion_s));
  return loops * motion_s / loop_s;
}

Result<ScenePerson> OtherPerson(uint32_t seed, size_t index) {
  const std::vector<std::string>& names = MotionNames();
  const size_t pick =
      std::min(names.size() - 1, static_cast<size_t>(Unit(seed, index, 0) * static_cast<double>(names.size())));
  Result<MotionClip> motion = ProceduralMotion(names[pick]);
  if (!motion.ok()) return motion.status();
  ScenePerson p;
  p.motion = std::move(*motion);
  p.motion.body.height_mm = 1550 + 10 * std::floor(Unit(seed, index, 1) * 36);
  p.motion_offset_s = Unit(seed, index, 2) * p.motion.duration_s;
  return p;
}

// Distance in the floor plane from (x, z) to a box's footprint.
double FootprintDistance(const RoomBox& b, double x, double z) {
  const double dx = std::max(0.0, std::abs(x - b.center_x_mm) - b.width_mm / 2.0);
  const double dz = std::max(0.0, std::abs(z - b.center_z_mm) - b.depth_mm / 2.0);
  return std::sqrt(dx * dx + dz * dz);
}

bool NearPath(const RoomBox& b, const PersonPath& path) {
  constexpr int kSteps = 32;
  for (int i = 0; i <= kSteps; ++i) {
    const double w = static_cast<double>(i) / kSteps;
    const double x = Lerp(path.start.x_mm, path.end.x_mm, w), z = Lerp(path.start.z_mm, path.end.z_mm, w);
    if (FootprintDistance(b, x, z) < kPathClearanceMm) return true;
  }
  return false;
}

}  // namespace

Placement PlacementOnPath(const PersonPath& path, double loop_phase) {
  double s = std::fmod(loop_phase + path.phase, 1.0);
  if (s < 0) s += 1.0;
  const double w = s < 0.5 ? 2 * s : 2 - 2 * s;  // there over the first half, back over the second
  return Placement{Lerp(path.start.x_mm, path.end.x_mm, w), Lerp(path.start.z_mm, path.end.z_mm, w),
                   Lerp(path.start.facing_deg, path.end.facing_deg, w)};
}

const std::vector<std::string>& SceneLayoutNames() {
  static const std::vector<std::string> names = {"side-by-side", "crossing", "passing", "mixed"};
  return names;
}

std::string DefaultSceneLayout(int people) {
  if (people <= 1) return "side-by-side";
  return people == 2 ? "crossing" : "mixed";
}

Status CheckSceneLayout(int people, const std::string& layout) {
  if (people < 1 || people > kMaxScenePeople)
    return Status::InvalidArgument("a scene has 1 to " + std::to_string(kMaxScenePeople) + " people, not " +
                                   std::to_string(people));
  const std::string name = layout.empty() ? DefaultSceneLayout(people) : layout;
  const std::vector<std::string>& names = SceneLayoutNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    return Status::InvalidArgument("unknown scene '" + name + "' (expected side-by-side, crossing, passing or mixed)");
  if (people < MinimumPeople(name))
    return Status::InvalidArgument("scene '" + name + "' needs at least " + std::to_string(MinimumPeople(name)) +
                                   " people");
  return Status::Ok();
}

Result<Scene> MakeScene(const SceneOptions& o, MotionClip first) {
  DEPTHCAP_RETURN_IF_ERROR(CheckSceneLayout(o.people, o.layout));
  Scene scene;
  scene.layout = o.layout.empty() ? DefaultSceneLayout(o.people) : o.layout;
  if (!(first.duration_s > 0)) return Status::InvalidArgument("motion '" + first.name + "' has no duration");

  scene.loop_s = o.people == 1 ? first.duration_s : std::max(kSceneWalkLoopS, first.duration_s);
  ScenePerson lead;
  lead.motion = std::move(first);
  scene.people.push_back(std::move(lead));
  for (size_t i = 1; i < static_cast<size_t>(o.people); ++i) {
    Result<ScenePerson> p = OtherPerson(o.seed, i);
    if (!p.ok()) return p.status();
    scene.people.push_back(std::move(*p));
  }
  for (size_t i = 0; i < scene.people.size(); ++i) {
    ScenePerson& p = scene.people[i];
    p.path = PathFor(scene.layout, static_cast<int>(i), o.people, o.distance_mm);
    if (o.people > 1) p.motion_rate = MotionRate(p.motion.duration_s, scene.loop_s);
  }
  return scene;
}

std::vector<PerformerInstance> SceneAt(const Scene& scene, double t_s) {
  std::vector<PerformerInstance> out;
  const double phase = scene.loop_s > 0 ? t_s / scene.loop_s : 0;
  for (const ScenePerson& p : scene.people) {
    const double motion_t = p.motion_offset_s + p.motion_rate * t_s;
    out.push_back({p.motion.body, SampleMotion(p.motion, motion_t), PlacementOnPath(p.path, phase)});
  }
  return out;
}

RoomSpec SceneRoom(const Scene& scene, uint32_t seed) {
  if (scene.people.size() <= 1) {
    const Placement at = scene.people.empty() ? Placement{} : scene.people.front().path.start;
    return RandomRoom(seed, at.x_mm, at.z_mm);
  }
  double nearest = std::numeric_limits<double>::infinity(), furthest = 0;
  for (const ScenePerson& p : scene.people) {
    for (const Placement& at : {p.path.start, p.path.end}) {
      nearest = std::min(nearest, at.z_mm);
      furthest = std::max(furthest, at.z_mm);
    }
  }
  RoomSpec room = RandomRoom(seed, 0, nearest);
  std::erase_if(room.boxes, [&](const RoomBox& b) {
    return std::any_of(scene.people.begin(), scene.people.end(),
                       [&](const ScenePerson& p) { return NearPath(b, p.path); });
  });
  room.back_wall_mm = std::max(room.back_wall_mm, furthest + 1000);
  return room;
}

}  // namespace depthcap
