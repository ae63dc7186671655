#include "tests/platform/kinect/performer_dump.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "platform/kinect/fakenect_dump.h"

namespace depthcap::testing {

PerformerDump MakePerformerDump(const std::string& name, int frames, double fps) {
  PerformerDump dump;
  dump.dir =
      (std::filesystem::temp_directory_path() / ("depthcap-kinect-" + name + "-" + std::to_string(getpid()))).string();
  std::filesystem::remove_all(dump.dir);
  kinect::DumpOptions options;
  options.fps = fps;
  Result<kinect::FakenectDumpWriter> writer = kinect::FakenectDumpWriter::Create(dump.dir, options);
  Result<MotionClip> motion = ProceduralMotion("high_wave");
  if (!writer.ok() || !motion.ok()) return dump;
  Placement where;
  where.z_mm = 2500;
  const uint32_t seed = 1;
  const PerformerRenderer renderer(RandomRoom(seed, where.x_mm, where.z_mm), kinect::kWidth, kinect::kHeight);
  for (int i = 0; i < frames; ++i) {
    const Pose pose = SampleMotion(*motion, static_cast<double>(i) / fps);
    PerformerFrame f = renderer.Render(motion->body, pose, where, FrameSeed(seed, static_cast<uint64_t>(i)));
    if (!writer->Add(f.frame).ok()) return dump;
    dump.depth.push_back(std::move(f.frame));
  }
  if (!writer->Finish().ok()) dump.depth.clear();
  return dump;
}

DepthComparison CompareDepth(const DepthFrame& got, const DepthFrame& expected) {
  static const kinect::MmToRawLookup lookup(kinect::MakeRawToMmTable(kinect::DepthParameters::Nominal()));
  DepthComparison c;
  double sum = 0;
  for (size_t i = 0; i < expected.depth_mm.size() && i < got.depth_mm.size(); ++i) {
    const uint16_t want = expected.depth_mm[i], have = got.depth_mm[i];
    const bool representable = lookup.Raw(want) != kinect::kRawNoReading;
    const int error = std::abs(static_cast<int>(have) - static_cast<int>(want));
    if (representable ? error > lookup.ErrorMm(want) : have != 0) {
      if (c.violations++ == 0) {
        c.first_violation = "pixel (" + std::to_string(i % static_cast<size_t>(expected.width)) + ", " +
                            std::to_string(i / static_cast<size_t>(expected.width)) + "): got " + std::to_string(have) +
                            " mm, expected " + std::to_string(want) + " mm";
      }
    }
    if (!representable) continue;
    c.max_error_mm = std::max(c.max_error_mm, error);
    sum += error;
    ++c.compared;
  }
  if (got.depth_mm.size() != expected.depth_mm.size()) c.violations += static_cast<long>(expected.depth_mm.size());
  c.mean_error_mm = c.compared > 0 ? sum / static_cast<double>(c.compared) : 0;
  return c;
}

}  // namespace depthcap::testing
