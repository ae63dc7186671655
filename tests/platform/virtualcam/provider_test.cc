// The synthetic performer as the virtual camera plays it, alone and with others
// (no OpenNI2 needed).
#include <catch2/catch.hpp>

#include <memory>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "platform/virtualcam/frame_provider.h"

namespace depthcap::virtualcam {
namespace {

std::unique_ptr<FrameProvider> Open(const std::string& uri) {
  Result<VirtualCameraSpec> spec = ParseVirtualCameraUri(uri);
  REQUIRE(spec.ok());
  Result<std::unique_ptr<FrameProvider>> p = OpenFrameProvider(*spec);
  REQUIRE(p.ok());
  return std::move(*p);
}

TEST_CASE("people=1 plays the default camera's frames, the one performer rendered alone") {
  const std::unique_ptr<FrameProvider> plain = Open(kDefaultUri);
  const std::unique_ptr<FrameProvider> one = Open("depthcap-virtual://synthetic?people=1&scene=side-by-side");
  REQUIRE(one->frame_count() == plain->frame_count());
  CHECK(one->description() == plain->description());
  // What the default camera has always played: high_wave at 30 fps, standing 2.5 m
  // away in RandomRoom(1, 0, 2500), the sensor seeded per frame.
  const MotionClip wave = *ProceduralMotion("high_wave");
  const PerformerRenderer alone(RandomRoom(1, 0, 2500), 320, 240);
  CHECK(plain->frame_count() == static_cast<size_t>(wave.duration_s * 30));
  for (size_t i : {size_t{0}, size_t{17}, size_t{45}}) {
    const DepthFrame expected =
        alone.Render(wave.body, SampleMotion(wave, static_cast<double>(i) / 30), Placement{0, 2500, 0}, FrameSeed(1, i))
            .frame;
    CHECK(plain->Frame(i).depth_mm == expected.depth_mm);
    CHECK(one->Frame(i).depth_mm == expected.depth_mm);
  }
}

TEST_CASE("people=2 plays a walking scene of its own loop") {
  const std::unique_ptr<FrameProvider> plain = Open(kDefaultUri);
  const std::unique_ptr<FrameProvider> two = Open("depthcap-virtual://synthetic?people=2&res=320x240");
  CHECK(two->frame_count() == 240);  // the 8 s walking loop at 30 fps
  CHECK_THAT(two->description(), Catch::Contains("2 people crossing"));
  CHECK(two->Frame(3).depth_mm != plain->Frame(3).depth_mm);
  CHECK(two->Frame(3).depth_mm == two->Frame(3).depth_mm);  // deterministic
}

TEST_CASE("empty=S plays the room alone for S seconds, then the scene from its start") {
  const std::unique_ptr<FrameProvider> two = Open("depthcap-virtual://synthetic?people=2");
  const std::unique_ptr<FrameProvider> later = Open("depthcap-virtual://synthetic?people=2&empty=0.5");
  REQUIRE(later->frame_count() == two->frame_count() + 15);
  CHECK_THAT(later->description(), Catch::Contains("after an empty room"));
  SceneOptions options;
  options.people = 2;
  Result<Scene> scene = MakeScene(options, *ProceduralMotion("high_wave"));
  REQUIRE(scene.ok());
  const PerformerRenderer room(SceneRoom(*scene, 1), 320, 240);
  for (size_t i : {size_t{0}, size_t{14}})
    CHECK(later->Frame(i).depth_mm == room.RenderPeople({}, FrameSeed(1, i)).frame.depth_mm);
  // Then the scene from its start, the sensor seeded by the frame's own index.
  CHECK(later->Frame(15).depth_mm == room.RenderPeople(SceneAt(*scene, 0), FrameSeed(1, 15)).frame.depth_mm);
  CHECK(later->Frame(45).depth_mm == room.RenderPeople(SceneAt(*scene, 1.0), FrameSeed(1, 45)).frame.depth_mm);
  CHECK(later->Frame(15).depth_mm != later->Frame(14).depth_mm);
}

}  // namespace
}  // namespace depthcap::virtualcam
