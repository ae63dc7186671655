// The procedural motions as keyframe tables: each keyframe is the rest pose with a few
// angles changed. Angles in degrees (see LimbAngles), offsets in mm for a 1.75 m body.
#include <functional>
#include <map>

#include "lib/performer/motion.h"

namespace depthcap {
namespace {

using Edit = std::function<void(PoseAngles&)>;

PoseAngles Rest(const Edit& edit = nullptr) {
  PoseAngles a = RestAngles();
  if (edit) edit(a);
  return a;
}

// Fists in front of the chest.
void Guard(LimbAngles& arm) { arm = {35, 15, 125, -25}; }

MotionClip Make(const std::string& name, double duration, std::vector<Keyframe> keys) {
  MotionClip m;
  m.name = name;
  m.duration_s = duration;
  m.keyframes = std::move(keys);
  return m;
}

MotionClip HighWave() {
  auto raised = [](float forearm) { return Rest([forearm](PoseAngles& a) { a.right_arm = {10, 150, 10, forearm}; }); };
  return Make("high_wave", 3.0,
              {{0.0, Rest()},
               {0.7, raised(165)},
               {1.0, raised(135)},
               {1.3, raised(200)},
               {1.6, raised(135)},
               {1.9, raised(200)},
               {2.3, raised(165)}});
}

MotionClip BothArmsUp() {
  const PoseAngles up = Rest([](PoseAngles& a) {
    a.left_arm = {5, 170, 5, 178};
    a.right_arm = {5, 170, 5, 178};
  });
  return Make("both_arms_up", 3.0, {{0.0, Rest()}, {1.0, up}, {1.8, up}});
}

MotionClip Squat() {
  const PoseAngles down = Rest([](PoseAngles& a) {
    a.spine_bend_deg = 30;
    a.left_leg = {85, 10, -20, 5};
    a.right_leg = {85, 10, -20, 5};
    a.left_arm = {110, 10, 110, 10};  // arms forward for balance (relative to the trunk)
    a.right_arm = {110, 10, 110, 10};
  });
  return Make("squat", 3.0, {{0.0, Rest()}, {1.1, down}, {1.7, down}});
}

MotionClip FrontKick() {
  const PoseAngles chamber = Rest([](PoseAngles& a) {
    Guard(a.left_arm), Guard(a.right_arm);
    a.right_leg = {80, 0, -5, 0};
  });
  const PoseAngles extend = Rest([](PoseAngles& a) {
    Guard(a.left_arm), Guard(a.right_arm);
    a.spine_bend_deg = -10;
    a.right_leg = {85, 0, 80, 0};
  });
  const PoseAngles guard = Rest([](PoseAngles& a) { Guard(a.left_arm), Guard(a.right_arm); });
  return Make("front_kick", 2.4, {{0.0, guard}, {0.6, chamber}, {0.9, extend}, {1.2, chamber}, {1.8, guard}});
}

MotionClip Punch() {
  const PoseAngles guard = Rest([](PoseAngles& a) { Guard(a.left_arm), Guard(a.right_arm); });
  const PoseAngles right = Rest([](PoseAngles& a) {
    Guard(a.left_arm);
    a.right_arm = {88, -8, 90, -8};
  });
  const PoseAngles left = Rest([](PoseAngles& a) {
    Guard(a.right_arm);
    a.left_arm = {88, -8, 90, -8};
  });
  return Make("punch", 2.0, {{0.0, guard}, {0.3, right}, {0.7, guard}, {1.3, left}, {1.7, guard}});
}

MotionClip SideStep() {
  auto step = [](float dx, float left_abduct, float right_abduct) {
    return Rest([=](PoseAngles& a) {
      a.root_offset.x = dx;
      a.left_leg = {0, left_abduct, 0, left_abduct};
      a.right_leg = {0, right_abduct, 0, right_abduct};
      a.left_arm.upper_abduct = 15, a.right_arm.upper_abduct = 15;
    });
  };
  return Make("side_step", 3.2,
              {{0.0, step(0, 0, 0)},
               {0.6, step(60, 0, 22)},
               {1.2, step(350, 4, 4)},
               {1.6, step(350, 4, 4)},
               {2.2, step(290, 22, 0)},
               {2.8, step(0, 0, 0)}});
}

MotionClip Bow() {
  const PoseAngles bowed = Rest([](PoseAngles& a) {
    a.spine_bend_deg = 55;
    a.left_arm = {55, 5, 55, 5};  // hanging straight down from the bent trunk
    a.right_arm = {55, 5, 55, 5};
  });
  return Make("bow", 3.0, {{0.0, Rest()}, {1.1, bowed}, {1.8, bowed}});
}

MotionClip Jump() {
  const PoseAngles crouch = Rest([](PoseAngles& a) {
    a.spine_bend_deg = 25;
    a.left_leg = {55, 5, -25, 5};
    a.right_leg = {55, 5, -25, 5};
    a.left_arm = {-30, 10, -20, 10};  // swung back
    a.right_arm = {-30, 10, -20, 10};
  });
  const PoseAngles air = Rest([](PoseAngles& a) {
    a.root_offset.y = 280;
    a.left_leg = {10, 5, -10, 5};
    a.right_leg = {10, 5, -10, 5};
    a.left_arm = {95, 15, 105, 15};  // swung up and forward
    a.right_arm = {95, 15, 105, 15};
  });
  return Make("jump", 3.0, {{0.0, Rest()}, {0.7, crouch}, {1.25, air}, {1.8, crouch}, {2.5, Rest()}});
}

MotionClip Idle() {
  const PoseAngles sway = Rest([](PoseAngles& a) {
    a.root_offset.x = 40;
    a.spine_bend_deg = 3;
    a.left_arm.upper_flex = 15, a.right_arm.upper_flex = -12;
  });
  return Make("idle", 4.0, {{0.0, Rest()}, {2.0, sway}});
}

const std::map<std::string, std::function<MotionClip()>>& Table() {
  static const std::map<std::string, std::function<MotionClip()>> table{
      {"high_wave", HighWave}, {"both_arms_up", BothArmsUp}, {"squat", Squat}, {"front_kick", FrontKick},
      {"punch", Punch},        {"side_step", SideStep},      {"bow", Bow},     {"jump", Jump},
      {"idle", Idle}};
  return table;
}

}  // namespace

const std::vector<std::string>& MotionNames() {
  static const std::vector<std::string> names{"high_wave", "both_arms_up", "squat", "front_kick", "punch",
                                              "side_step", "bow",          "jump",  "idle"};
  return names;
}

Result<MotionClip> ProceduralMotion(const std::string& name) {
  const auto it = Table().find(name);
  if (it != Table().end()) return it->second();
  std::string known;
  for (const std::string& n : MotionNames()) known += (known.empty() ? "" : ", ") + n;
  return Status::NotFound("no procedural motion '" + name + "' (known: " + known + ")");
}

}  // namespace depthcap
