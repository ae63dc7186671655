// Scenes of one to four synthetic performers for PerformerRenderer::RenderPeople: who
// moves how, how tall, and where they walk over a loop. Deterministic from a seed.
//
// Layouts (the nearest person `distance_mm` from the camera, the others up to 1.4 m
// behind; everyone faces the camera):
//   side-by-side  nobody moves: people side by side across the image at different
//                 depths, nobody crossing anybody.
//   crossing      people 0 and 1 swap sides over the loop, person 1 walking behind
//                 person 0 (0.8 m further away); the others stand aside.
//   passing       person 0 stands in the middle, 0.9 m behind the line person 1 walks
//                 along, in front of them from one side to the other (hiding them for
//                 part of the loop); the others stand aside, further back.
//   mixed         people 0 and 1 cross as in `crossing` and person 2 passes in front
//                 of both, at another time of the loop; person 3 stands aside.
// Paths are walked there and back: start to end over the first half of the loop, end
// to start over the second, so the scene loops without a jump. Each person's motion
// is sped up or slowed down to loop a whole number of times per
// scene loop (the procedural motions, 2-4 s long, by at most a fifth).
// Thread-safety: values and pure functions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/synth/room.h"

namespace depthcap {

inline constexpr int kMaxScenePeople = 4;
inline constexpr double kSceneWalkLoopS = 8.0;  // the loop of a scene of 2+ people

// A straight walk, there and back once per loop. start == end: standing still.
struct PersonPath {
  Placement start, end;
  double phase = 0;  // in [0, 1): where in the loop the person is at t = 0
};

// The placement at `loop_phase` (any real; wraps to [0, 1)). Exactly `start` when the
// path stands still.
Placement PlacementOnPath(const PersonPath& path, double loop_phase);

struct ScenePerson {
  MotionClip motion;           // its body is the person's shape
  double motion_offset_s = 0;  // the motion's time at the scene's t = 0
  double motion_rate = 1;      // motion seconds per scene second
  PersonPath path;
};

struct Scene {
  std::string layout;  // one of SceneLayoutNames()
  double loop_s = 0;   // one person: the motion's duration; more: the longer of that and kSceneWalkLoopS
  std::vector<ScenePerson> people;
};

struct SceneOptions {
  int people = 1;             // 1..kMaxScenePeople
  std::string layout;         // "" = DefaultSceneLayout(people)
  double distance_mm = 2500;  // the nearest person's depth (world Z)
  uint32_t seed = 1;          // the others' motions, heights and motion offsets
};

// "side-by-side", "crossing", "passing", "mixed".
const std::vector<std::string>& SceneLayoutNames();

// side-by-side for 1 person, crossing for 2, mixed for 3 and 4.
std::string DefaultSceneLayout(int people);

// Ok when `layout` ("" = the default) is a layout for `people` (1..kMaxScenePeople)
// people; otherwise InvalidArgument saying why (crossing and passing need 2, mixed 3).
Status CheckSceneLayout(int people, const std::string& layout);

// The scene of `options` whose person 0 is `first` (its motion and body as given);
// the others get procedural motions and heights (1550..1900 mm) drawn from the seed.
// One person: standing still at (0, distance_mm), the motion from its start at rate 1
// (what PerformerRenderer::Render has always been given). InvalidArgument from
// CheckSceneLayout, or for a motion of no duration.
Result<Scene> MakeScene(const SceneOptions& options, MotionClip first);

// Everyone's shape, pose and placement at scene time t_s (any real: the scene loops).
std::vector<PerformerInstance> SceneAt(const Scene& scene, double t_s);

// The room of a scene: RandomRoom(seed, ...) around person 0 for one person; for
// more, around (0, the nearest person's depth), without the boxes that come within 0.45 m of
// anybody's path and with the back wall at least 1 m behind the furthest person.
RoomSpec SceneRoom(const Scene& scene, uint32_t seed);

}  // namespace depthcap
