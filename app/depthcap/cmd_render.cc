// depthcap render: a synthetic performer (procedural motion or BVH), alone or with up
// to three others in a scene (lib/performer/scene.h), rendered into a generated room,
// written as raw depth frames with the exact ground-truth skeletons, or as a fakenect
// dump that the Kinect v1 driver replays (docs/kinect-v1.md).
#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/performer/bvh_motion.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/performer/scene.h"
#include "platform/fs/atomic_file.h"
#include "platform/kinect/fakenect_dump.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

struct RenderArgs {
  std::string motion, bvh, out, fakenect, scene;
  int people = 1;
  long frames = 0;  // 0 = one loop
  double fps = 30, height_mm = 0, distance_mm = 2500;
  int width = 320, height = 240;
  uint32_t seed = 1;
};

bool ParseSize(const std::string& s, int* w, int* h) {
  if (s == "320x240") return *w = 320, *h = 240, true;
  if (s == "640x480") return *w = 640, *h = 480, true;
  return false;
}

bool ParseRenderArgs(const std::vector<std::string>& args, RenderArgs* a) {
  ArgParser p("render", args);
  a->motion = p.Option("--motion", "");
  a->bvh = p.Option("--bvh", "");
  a->out = p.Option("--out", "");
  a->fakenect = p.Option("--fakenect", "");
  a->frames = p.IntOption("--frames", 0);
  a->fps = p.DoubleOption("--fps", 30);
  a->seed = static_cast<uint32_t>(p.IntOption("--seed", 1, 0, UINT32_MAX));
  a->height_mm = p.DoubleOption("--height-mm", 0);
  a->distance_mm = p.DoubleOption("--distance-mm", 2500);
  const long people = p.IntOption("--people", 1);
  a->scene = p.Option("--scene", "");
  const bool dump = !a->fakenect.empty();
  const std::string size = p.Option("--size", dump ? "640x480" : "320x240");
  if (a->motion.empty() == a->bvh.empty()) p.Error("give exactly one of --motion NAME and --bvh FILE");
  if (a->out.empty() == a->fakenect.empty()) p.Error("give exactly one of --out DIR and --fakenect DIR");
  if (!ParseSize(size, &a->width, &a->height)) p.Error("--size must be 320x240 or 640x480, not '" + size + "'");
  if (dump && a->width != kinect::kWidth) p.Error("a fakenect dump is 640x480 (the Kinect's depth size)");
  if (!(a->fps > 0 && a->fps <= 1000)) p.Error("--fps must be in (0, 1000]");
  if (a->frames < 0) p.Error("--frames must not be negative");
  if (a->height_mm != 0 && !(a->height_mm >= 500 && a->height_mm <= 2500)) p.Error("--height-mm must be 500..2500");
  if (!(a->distance_mm >= 800 && a->distance_mm <= 5000)) p.Error("--distance-mm must be 800..5000");
  if (people < 1 || people > kMaxScenePeople) {
    p.Error("--people must be 1..4");
  } else {
    a->people = static_cast<int>(people);
    const Status layout = CheckSceneLayout(a->people, a->scene);
    if (!layout.ok()) p.Error("--scene: " + layout.message());
  }
  return p.Finish(0, 0);
}

Result<MotionClip> LoadMotion(const RenderArgs& a) {
  if (!a.motion.empty()) {
    Result<MotionClip> m = ProceduralMotion(a.motion);
    if (m.ok() && a.height_mm > 0) m->body.height_mm = a.height_mm;
    return m;
  }
  Result<BvhClip> clip = ReadBvhFile(a.bvh);
  if (!clip.ok()) return clip.status();
  BvhImportOptions options;
  options.height_mm = a.height_mm;
  return MotionFromBvh(*clip, options);
}

std::vector<uint8_t> LittleEndian(const std::vector<uint16_t>& depth) {
  std::vector<uint8_t> bytes(depth.size() * 2);
  for (size_t i = 0; i < depth.size(); ++i) {
    bytes[2 * i] = static_cast<uint8_t>(depth[i] & 0xFF);
    bytes[2 * i + 1] = static_cast<uint8_t>(depth[i] >> 8);
  }
  return bytes;
}

void AppendSkeleton(size_t frame, const Skeleton& s, std::string* text) {
  char line[128];
  for (size_t j = 0; j < kJointCount; ++j) {
    const Point3& p = s.joints[j].position;
    const std::string name(JointName(static_cast<Joint>(j)));
    std::snprintf(line, sizeof line, "%zu %s %.1f %.1f %.1f\n", frame, name.c_str(), static_cast<double>(p.x),
                  static_cast<double>(p.y), static_cast<double>(p.z));
    *text += line;
  }
}

// truth.csv: every person's joints (camera frame, mm) and visible pixel count.
constexpr const char* kTruthHeader = "frame,person,joint,x_mm,y_mm,z_mm,visible_px\n";

void AppendTruth(size_t frame, const MultiPerformerFrame& f, std::string* text) {
  char line[160];
  for (size_t person = 0; person < f.truth.size(); ++person) {
    const size_t visible = f.visible[person].count();
    for (size_t j = 0; j < kJointCount; ++j) {
      const Point3& p = f.truth[person].joints[j].position;
      const std::string name(JointName(static_cast<Joint>(j)));
      std::snprintf(line, sizeof line, "%zu,%zu,%s,%.1f,%.1f,%.1f,%zu\n", frame, person, name.c_str(),
                    static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z), visible);
      *text += line;
    }
  }
}

Status WriteText(const std::string& path, const std::string& text) {
  return WriteFileAtomically(path, std::vector<uint8_t>(text.begin(), text.end()));
}

std::string FrameName(size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "frame-%05zu.u16", i);
  return name;
}

// Where the frames go: DIR/frame-NNNNN.u16 (mm, little-endian), or a fakenect dump
// (11-bit raw values, INDEX.txt written at the end).
class FrameSink {
 public:
  static Result<FrameSink> Open(const RenderArgs& a) {
    FrameSink sink;
    sink.dir_ = a.fakenect.empty() ? a.out : a.fakenect;
    if (a.fakenect.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(a.out, ec);
      if (ec) return Status::IOError(a.out + ": cannot create folder: " + ec.message());
      return sink;
    }
    kinect::DumpOptions options;
    options.fps = a.fps;
    Result<kinect::FakenectDumpWriter> writer = kinect::FakenectDumpWriter::Create(a.fakenect, options);
    if (!writer.ok()) return writer.status();
    sink.dump_ = std::make_unique<kinect::FakenectDumpWriter>(std::move(*writer));
    return sink;
  }
  const std::string& dir() const { return dir_; }
  std::string Name(size_t i) const { return dump_ ? dump_->FrameName(i) : FrameName(i); }
  Status Add(size_t i, const DepthFrame& frame) {
    if (dump_) return dump_->Add(frame);
    return WriteFileAtomically(dir_ + "/" + FrameName(i), LittleEndian(frame.depth_mm));
  }
  Status Finish() { return dump_ ? dump_->Finish() : Status::Ok(); }

 private:
  std::string dir_;
  std::unique_ptr<kinect::FakenectDumpWriter> dump_;
};

Result<Scene> LoadScene(const RenderArgs& a) {
  Result<MotionClip> motion = LoadMotion(a);
  if (!motion.ok()) return motion.status();
  SceneOptions options;
  options.people = a.people;
  options.layout = a.scene;
  options.distance_mm = a.distance_mm;
  options.seed = a.seed;
  return MakeScene(options, std::move(*motion));
}

int Fail(const Status& s) {
  std::fprintf(stderr, "depthcap render: %s\n", s.ToString().c_str());
  return 1;
}

int RunRender(const std::vector<std::string>& args) {
  RenderArgs a;
  if (!ParseRenderArgs(args, &a)) return 2;
  const Result<Scene> scene = LoadScene(a);
  if (!scene.ok()) return Fail(scene.status());
  Result<FrameSink> sink = FrameSink::Open(a);
  if (!sink.ok()) return Fail(sink.status());
  const size_t frames = a.frames > 0 ? static_cast<size_t>(a.frames)
                                     : static_cast<size_t>(std::max(1.0, std::round(scene->loop_s * a.fps)));
  const PerformerRenderer renderer(SceneRoom(*scene, a.seed), a.width, a.height);
  Progress progress("render", frames);
  std::string skeleton, truth = kTruthHeader;
  double render_ms = 0;
  for (size_t i = 0; i < frames; ++i) {
    const std::vector<PerformerInstance> people = SceneAt(*scene, static_cast<double>(i) / a.fps);
    const auto start = std::chrono::steady_clock::now();
    const MultiPerformerFrame f = renderer.RenderPeople(people, FrameSeed(a.seed, i));
    render_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (const Status written = sink->Add(i, f.frame); !written.ok()) return Fail(written);
    AppendSkeleton(i, f.truth.front(), &skeleton);
    AppendTruth(i, f, &truth);
    progress.Update(i + 1, sink->Name(i));
  }
  progress.Finish();
  Status written = WriteText(sink->dir() + "/skeleton.txt", skeleton);
  if (written.ok()) written = WriteText(sink->dir() + "/truth.csv", truth);
  if (written.ok()) written = sink->Finish();
  if (!written.ok()) return Fail(written);
  const std::string who = scene->people.size() == 1
                              ? scene->people.front().motion.name
                              : std::to_string(scene->people.size()) + " people (" + scene->layout + ", person 0 " +
                                    scene->people.front().motion.name + ")";
  std::printf("render: %zu frames of %s, %dx%d, into %s%s; %.2f ms per frame (render + sensor model)\n", frames,
              who.c_str(), a.width, a.height, sink->dir().c_str(), a.fakenect.empty() ? "" : " (fakenect dump)",
              render_ms / static_cast<double>(frames));
  return 0;
}

const CommandRegistration kRender{
    "render",
    "(--motion NAME | --bvh FILE) (--out DIR | --fakenect DIR) [--frames N] [--fps F] [--size 320x240|640x480] "
    "[--seed S] [--height-mm H] [--distance-mm D] [--people 1..4] [--scene side-by-side|crossing|passing|mixed]",
    "render a synthetic performer (with --people N, a scene of N: person 0 the motion given, the others drawn "
    "from the seed; --scene default side-by-side for 1, crossing for 2, mixed for 3-4) into a generated room: "
    "DIR/frame-NNNNN.u16 (or a fakenect dump: INDEX.txt + d-*.pgm, 640x480) + DIR/skeleton.txt (person 0: "
    "frame joint x y z) + DIR/truth.csv (frame,person,joint,x_mm,y_mm,z_mm,visible_px: camera frame, and the "
    "pixels where that person is the nearest surface)",
    RunRender};

}  // namespace
}  // namespace depthcap::app
