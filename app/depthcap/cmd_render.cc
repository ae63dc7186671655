// depthcap render: a synthetic performer (procedural motion or BVH) rendered into a
// generated room, written as raw depth frames with the exact ground-truth skeleton,
// or as a fakenect dump that the Kinect v1 driver replays (docs/kinect-v1.md).
#include <algorithm>
#include <chrono>
#include <cmath>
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
#include "platform/fs/atomic_file.h"
#include "platform/kinect/fakenect_dump.h"
#include "platform/term/progress.h"

namespace depthcap::app {
namespace {

struct RenderArgs {
  std::string motion, bvh, out, fakenect;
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
  a->seed = static_cast<uint32_t>(p.IntOption("--seed", 1));
  a->height_mm = p.DoubleOption("--height-mm", 0);
  a->distance_mm = p.DoubleOption("--distance-mm", 2500);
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

int RunRender(const std::vector<std::string>& args) {
  RenderArgs a;
  if (!ParseRenderArgs(args, &a)) return 2;
  const Result<MotionClip> motion = LoadMotion(a);
  if (!motion.ok()) {
    std::fprintf(stderr, "depthcap render: %s\n", motion.status().ToString().c_str());
    return 1;
  }
  Result<FrameSink> sink = FrameSink::Open(a);
  if (!sink.ok()) {
    std::fprintf(stderr, "depthcap render: %s\n", sink.status().ToString().c_str());
    return 1;
  }
  const size_t frames = a.frames > 0 ? static_cast<size_t>(a.frames)
                                     : static_cast<size_t>(std::max(1.0, std::round(motion->duration_s * a.fps)));
  Placement where;
  where.z_mm = a.distance_mm;
  const PerformerRenderer renderer(RandomRoom(a.seed, where.x_mm, where.z_mm), a.width, a.height);
  Progress progress("render", frames);
  std::string skeleton;
  double render_ms = 0;
  for (size_t i = 0; i < frames; ++i) {
    const Pose pose = SampleMotion(*motion, static_cast<double>(i) / a.fps);
    const auto start = std::chrono::steady_clock::now();
    PerformerFrame f = renderer.Render(motion->body, pose, where, FrameSeed(a.seed, i));
    render_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const Status written = sink->Add(i, f.frame);
    if (!written.ok()) {
      std::fprintf(stderr, "depthcap render: %s\n", written.ToString().c_str());
      return 1;
    }
    AppendSkeleton(i, f.truth, &skeleton);
    progress.Update(i + 1, sink->Name(i));
  }
  progress.Finish();
  Status written =
      WriteFileAtomically(sink->dir() + "/skeleton.txt", std::vector<uint8_t>(skeleton.begin(), skeleton.end()));
  if (written.ok()) written = sink->Finish();
  if (!written.ok()) {
    std::fprintf(stderr, "depthcap render: %s\n", written.ToString().c_str());
    return 1;
  }
  std::printf("render: %zu frames of %s, %dx%d, into %s%s; %.2f ms per frame (render + sensor model)\n", frames,
              motion->name.c_str(), a.width, a.height, sink->dir().c_str(),
              a.fakenect.empty() ? "" : " (fakenect dump)", render_ms / static_cast<double>(frames));
  return 0;
}

const CommandRegistration kRender{
    "render",
    "(--motion NAME | --bvh FILE) (--out DIR | --fakenect DIR) [--frames N] [--fps F] [--size 320x240|640x480] "
    "[--seed S] [--height-mm H] [--distance-mm D]",
    "render a synthetic performer into a generated room: DIR/frame-NNNNN.u16 (or a fakenect dump: INDEX.txt + "
    "d-*.pgm, 640x480) + DIR/skeleton.txt",
    RunRender};

}  // namespace
}  // namespace depthcap::app
