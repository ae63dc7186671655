// The synthetic performer (procedural or BVH motions), alone or in a scene of
// several people (lib/performer/scene.h), as a FrameProvider.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "lib/performer/bvh_motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "platform/virtualcam/providers.h"

namespace depthcap::virtualcam {
namespace {

constexpr double kPerformerFps = 30.0;

class PerformerProvider : public FrameProvider {
 public:
  PerformerProvider(Scene scene, const VirtualCameraSpec& spec, std::string description)
      : scene_(std::move(scene)),
        renderer_(SceneRoom(scene_, spec.seed), spec.width, spec.height),
        width_(spec.width),
        height_(spec.height),
        seed_(spec.seed),
        fps_(spec.fps > 0 ? spec.fps : kPerformerFps),
        empty_(static_cast<size_t>(std::round(spec.empty_s * fps_))),
        count_(empty_ + static_cast<size_t>(std::max(1.0, std::round(scene_.loop_s * fps_)))),
        description_(std::move(description)) {}
  int width() const override { return width_; }
  int height() const override { return height_; }
  double fps() const override { return fps_; }
  size_t frame_count() const override { return count_; }
  const Intrinsics& intrinsics() const override { return renderer_.intrinsics(); }
  std::string description() const override { return description_; }
  // The first empty_ frames: the room alone; then the scene from its start.
  DepthFrame Frame(size_t i) const override {
    if (i < empty_) return renderer_.RenderPeople({}, FrameSeed(seed_, i)).frame;
    const std::vector<PerformerInstance> people = SceneAt(scene_, static_cast<double>(i - empty_) / fps_);
    return renderer_.RenderPeople(people, FrameSeed(seed_, i)).frame;
  }

 private:
  Scene scene_;
  PerformerRenderer renderer_;
  int width_, height_;
  uint32_t seed_;
  double fps_;
  size_t empty_;  // frames of the empty room first
  size_t count_;
  std::string description_;
};

Result<MotionClip> MotionFor(const VirtualCameraSpec& spec) {
  if (spec.kind == SourceKind::kSynthetic) {
    Result<MotionClip> motion = ProceduralMotion(spec.motion);
    if (motion.ok()) motion->body.height_mm = spec.performer_height_mm;
    return motion;
  }
  Result<BvhClip> clip = ReadBvhFile(spec.path);
  if (!clip.ok()) return clip.status();
  BvhImportOptions options;
  options.height_mm = spec.performer_height_mm;
  options.keep_travel = true;
  return MotionFromBvh(*clip, options);
}

}  // namespace

Result<std::unique_ptr<FrameProvider>> OpenPerformerProvider(const VirtualCameraSpec& spec) {
  Result<MotionClip> motion = MotionFor(spec);
  if (!motion.ok()) return motion.status();
  if (motion->duration_s <= 0) return Status::InvalidArgument("motion '" + motion->name + "' has no duration");
  SceneOptions options;
  options.people = spec.people;
  options.layout = spec.scene;
  options.distance_mm = spec.distance_mm;
  options.seed = spec.seed;
  Result<Scene> scene = MakeScene(options, std::move(*motion));
  if (!scene.ok()) return scene.status();
  std::string name = spec.kind == SourceKind::kSynthetic
                         ? "synthetic " + spec.motion
                         : "bvh " + std::filesystem::path(spec.path).filename().string();
  if (spec.people > 1) name += ", " + std::to_string(spec.people) + " people " + scene->layout;
  if (spec.empty_s > 0) name += ", after an empty room";
  return std::unique_ptr<FrameProvider>(new PerformerProvider(std::move(*scene), spec, name));
}

Result<std::unique_ptr<FrameProvider>> OpenFrameProvider(const VirtualCameraSpec& spec) {
  if (spec.kind == SourceKind::kSynthetic || spec.kind == SourceKind::kBvh) return OpenPerformerProvider(spec);
  return OpenRecordingProvider(spec);
}

}  // namespace depthcap::virtualcam
