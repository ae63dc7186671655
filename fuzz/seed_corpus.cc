// depthcap_fuzz_seeds OUT DOCS: writes the fuzzers' seed corpus into OUT/<target>/,
// every seed made by the project's own code (nothing copied from data sets):
//   mat             crafted .mat files (tests/support/mat_writer.h) of a rendered frame
//   msr_skeleton    skeleton3D.txt of the performer's exact joints
//   raw_u16         a 32x24 crop of a rendered performer frame (fuzz/raw_u16_fuzz.cc)
//   bvh             a BVH clip built from the performer's joints
//   config          the example configuration and printed ones
//   config_override KEY=VALUE lines from a printed configuration
//   db_import       the export text of a motion made from rendered frames
//   virtualcam_uri  the URI forms of uri.h and the URIs in DOCS/*.md
// Each seed the reader should accept is checked to be accepted; exit 1 if not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "lib/config/daemon_config.h"
#include "lib/descriptor/descriptor.h"
#include "lib/io/file_bytes.h"
#include "lib/io/msr_action3d.h"
#include "lib/io/raw_u16.h"
#include "lib/io/recording.h"
#include "lib/performer/bvh.h"
#include "lib/performer/motion.h"
#include "lib/performer/render.h"
#include "lib/store/text_format.h"
#include "platform/virtualcam/uri.h"
#include "tests/support/mat_writer.h"

namespace depthcap {
namespace {

namespace fs = std::filesystem;
using testing::CraftedVariable;

constexpr int kWidth = 320, kHeight = 240;
constexpr int kFrames = 3;

bool failed = false;

void Expect(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "depthcap_fuzz_seeds: %s\n", what.c_str());
    failed = true;
  }
}

void WriteSeed(const fs::path& out, const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(out / target);
  std::ofstream(out / target / name, std::ios::binary | std::ios::trunc) << bytes;
}

void WriteSeed(const fs::path& out, const std::string& target, const std::string& name,
               const std::vector<uint8_t>& bytes) {
  WriteSeed(out, target, name, std::string(bytes.begin(), bytes.end()));
}

// Frames of the high wave at 30 fps, ideal depth (compresses well, as MSR files do).
std::vector<PerformerFrame> RenderPerformer() {
  const RoomSpec room;
  const PerformerRenderer renderer(room, kWidth, kHeight);
  const MotionClip clip = *ProceduralMotion("high_wave");
  std::vector<PerformerFrame> frames;
  for (int t = 0; t < kFrames; ++t) {
    frames.push_back(renderer.Render(clip.body, SampleMotion(clip, t / 3.0), Placement{}, FrameSeed(1, t), false));
  }
  return frames;
}

// MSR units, column-major rows x columns x frames.
std::vector<double> MsrVolume(const std::vector<PerformerFrame>& frames, size_t count) {
  std::vector<double> v;
  for (size_t t = 0; t < count; ++t) {
    for (int c = 0; c < kWidth; ++c) {
      for (int r = 0; r < kHeight; ++r)
        v.push_back(std::round(frames[t].frame.at(c, r) * kMsrDepthUnitsPerMetre / 1000.0));
    }
  }
  return v;
}

void MatSeeds(const fs::path& out, const std::vector<PerformerFrame>& frames) {
  const fs::path dir = out / "mat";
  fs::create_directories(dir);
  const std::vector<double> two = MsrVolume(frames, 2);
  Expect(testing::WriteMat((dir / "libmatio_2_frames.mat").string(), "depth", kHeight, kWidth, 2, two),
         "libmatio cannot write a seed");
  Expect(ReadRecording((dir / "libmatio_2_frames.mat").string()).ok(), "mat seed refused");
  Expect(testing::WriteMat((dir / "int32.mat").string(), "depth", 4, 4, 1, std::vector<double>(16, 7.0),
                           testing::MatKind::kInt32),
         "libmatio cannot write a seed");
  CraftedVariable uint16;
  uint16.data_type = 4;  // miUINT16
  std::vector<uint16_t> units;
  for (double v : MsrVolume(frames, 1)) units.push_back(static_cast<uint16_t>(v));
  uint16.data = testing::Uint16Bytes(units);
  WriteSeed(out, "mat", "crafted_uint16_deflate.mat", CraftMat(uint16, testing::Compression::kDeflate));
  Expect(ReadRecording((dir / "crafted_uint16_deflate.mat").string()).ok(), "crafted mat seed refused");
  CraftedVariable small;
  small.dims = {2, 3};
  small.data = testing::DoubleBytes({1, 2, 3, 4, 5, 6});
  WriteSeed(out, "mat", "crafted_2x3_plain.mat", CraftMat(small, testing::Compression::kNone));
  WriteSeed(out, "mat", "crafted_2x3_stored.mat", CraftMat(small, testing::Compression::kStored));
}

std::string MsrSkeletonText(const std::vector<PerformerFrame>& frames) {
  std::ostringstream text;
  text.precision(6);
  for (const PerformerFrame& f : frames) {
    for (size_t j = 0; j < 20; ++j) {
      const Point3& p = f.truth.joints[j % kJointCount].position;
      text << p.x / 1000 << ' ' << p.y / 1000 << ' ' << p.z / 1000 << " 1\n";
    }
  }
  return text.str();
}

// A kRawSeedWidth x kRawSeedHeight crop of `frame` around its centre, as raw .u16
// bytes; the first sample's low byte is set so that raw_u16_fuzz reads the input as
// kRawSeedWidth wide (width = 1 + first byte % 64). Small, so that a run is quick.
constexpr int kRawSeedWidth = 32, kRawSeedHeight = 24;
std::string RawCrop(const DepthFrame& frame) {
  std::string bytes;
  const int left = (frame.width - kRawSeedWidth) / 2, top = (frame.height - kRawSeedHeight) / 2;
  for (int r = top; r < top + kRawSeedHeight; ++r) {
    for (int c = left; c < left + kRawSeedWidth; ++c) {
      const uint16_t d = frame.at(c, r);
      bytes.push_back(static_cast<char>(d & 0xff));
      bytes.push_back(static_cast<char>(d >> 8));
    }
  }
  bytes[0] = static_cast<char>((static_cast<unsigned char>(bytes[0]) & 0xc0) | (kRawSeedWidth - 1));
  return bytes;
}

// A BVH hierarchy named as lib/performer/bvh_motion.h maps it, offsets in mm from the
// first frame's joints; frames move the root and bend the spine.
std::string BvhText(const Skeleton& s) {
  struct Node {
    const char* name;
    int joint;
    int parent;
  };  // parent: index into nodes
  const Node nodes[] = {{"Hips", -1, -1},       {"Spine", 2, 0},       {"Neck", 1, 1},       {"Head", 0, 2},
                        {"LeftArm", 3, 1},      {"LeftForeArm", 4, 4}, {"LeftHand", 5, 5},   {"RightArm", 6, 1},
                        {"RightForeArm", 7, 7}, {"RightHand", 8, 8},   {"LeftUpLeg", 9, 0},  {"LeftLeg", 10, 10},
                        {"LeftFoot", 11, 11},   {"RightUpLeg", 12, 0}, {"RightLeg", 13, 13}, {"RightFoot", 14, 14}};
  constexpr int kNodes = sizeof nodes / sizeof nodes[0];
  auto position = [&](int n) {
    if (nodes[n].joint >= 0) return s.joints[static_cast<size_t>(nodes[n].joint)].position;
    const Point3 l = s.joints[9].position, r = s.joints[12].position;
    return Point3{(l.x + r.x) / 2, (l.y + r.y) / 2, (l.z + r.z) / 2};
  };
  std::ostringstream bvh;
  std::function<void(int, int)> write = [&](int n, int depth) {
    const std::string pad(static_cast<size_t>(depth) * 2, ' ');
    const Point3 p = position(n);
    const Point3 q = nodes[n].parent >= 0 ? position(nodes[n].parent) : Point3{0, 0, 0};
    bvh << pad << (n == 0 ? "ROOT " : "JOINT ") << nodes[n].name << "\n" << pad << "{\n";
    bvh << pad << "  OFFSET " << p.x - q.x << ' ' << p.y - q.y << ' ' << p.z - q.z << "\n";
    bvh << pad << "  CHANNELS " << (n == 0 ? "6 Xposition Yposition Zposition " : "3 ")
        << "Zrotation Xrotation Yrotation\n";
    bool leaf = true;
    for (int c = 0; c < kNodes; ++c) {
      if (nodes[c].parent == n) {
        leaf = false;
        write(c, depth + 1);
      }
    }
    if (leaf) bvh << pad << "  End Site\n" << pad << "  {\n" << pad << "    OFFSET 0 80 0\n" << pad << "  }\n";
    bvh << pad << "}\n";
  };
  bvh << "HIERARCHY\n";
  write(0, 0);
  bvh << "MOTION\nFrames: " << kFrames << "\nFrame Time: 0.0333333\n";
  for (int t = 0; t < kFrames; ++t) {
    bvh << 10 * t << " 900 0 0 0 0";
    for (int n = 1; n < kNodes; ++n) bvh << (n == 1 ? " " + std::to_string(5 * t) + " 0 0" : " 0 0 0");
    bvh << "\n";
  }
  return bvh.str();
}

void ConfigSeeds(const fs::path& out) {
  WriteSeed(out, "config", "example.toml", ExampleConfigText());
  Expect(ParseDaemonConfig(ExampleConfigText(), "example.toml", nullptr).ok(), "example config refused");
  DaemonConfig two;
  Expect(ApplyOverride(&two, "target.1.port=9001").ok() && ApplyOverride(&two, "target.1.joints=head,l_hand").ok() &&
             ApplyOverride(&two, "camera.uri=depthcap-virtual://synthetic?motion=squat").ok(),
         "override refused");
  const std::string printed = DaemonConfigToToml(two);
  WriteSeed(out, "config", "printed.toml", printed);
  // The input that once stopped toml++ on an assertion (text_limits.h): refused now.
  const std::string brace = "[camera]\nuri = [}\n";
  WriteSeed(out, "config", "array-brace.toml", brace);
  Expect(!ParseDaemonConfig(brace, "array-brace.toml", nullptr).ok(), "'[}' accepted");
  // Every printed key as an override line: "[camera]" + "uri = \"x\"" -> camera.uri=x.
  std::istringstream lines(printed);
  std::string line, section, overrides;
  int targets = -1;
  while (std::getline(lines, line)) {
    if (line == "[[target]]") {
      section = "target." + std::to_string(++targets);
    } else if (line.size() > 2 && line.front() == '[') {
      section = line.substr(1, line.size() - 2);
    } else if (const size_t eq = line.find(" = "); eq != std::string::npos && line[0] != '#') {
      std::string value = line.substr(eq + 3);
      if (value.size() >= 2 && value.front() == '"') value = value.substr(1, value.size() - 2);
      if (value.size() >= 2 && value.front() == '[') {
        value = std::regex_replace(value.substr(1, value.size() - 2), std::regex("[\" ]"), "");
      }
      overrides += section + "." + line.substr(0, eq) + "=" + value + "\n";
    }
  }
  WriteSeed(out, "config_override", "printed.txt", overrides);
  WriteSeed(out, "config_override", "examples.txt",
            "camera.uri=depthcap-virtual://synthetic?motion=wave\nmatching.window=12\nlog.level=debug\n"
            "camera.realtime=false\noutput.heartbeat_hz=0\ntarget.0.port=9001\ntarget.0.joints=head,l_hand\n");
}

Motion PerformerMotion(const std::vector<PerformerFrame>& frames, const DescriptorParams& params) {
  Motion m;
  m.uuid = "00000000-0000-4000-8000-000000000001";
  m.name = "high_wave";
  m.action = "high arm wave";
  m.source = "performer/high wave";
  m.fps = 30;
  m.created_at = "2026-01-01T00:00:00Z";
  for (size_t t = 0; t < frames.size(); ++t) {
    MotionFrame f;
    f.frame_index = static_cast<uint32_t>(t);
    Result<Descriptor> d = DescribeMask(frames[t].mask, params);
    Expect(d.ok(), "the rendered performer has no outline");
    if (d.ok()) f.descriptor = *d;
    f.skeleton = frames[t].truth;
    f.stats.pixel_count = static_cast<uint32_t>(frames[t].mask.count());
    f.stats.median_depth_mm = 2500;
    f.has_live = t % 2 == 1;
    if (f.has_live) f.live = frames[t].truth;
    if (t == 2) f.projection.assign(32, 16384);
    m.frames.push_back(f);
  }
  m.content_hash = ContentHash(m.frames);
  return m;
}

void UriSeeds(const fs::path& out, const fs::path& docs) {
  std::vector<std::string> uris;
  std::istringstream help(virtualcam::VirtualCameraUriHelp());
  for (std::string line; std::getline(help, line);) {
    if (virtualcam::IsVirtualCameraUri(line)) uris.push_back(line);
  }
  const std::regex in_docs(R"(depthcap-virtual://[^\s`|'")]*)");
  for (const fs::directory_entry& e : fs::directory_iterator(docs)) {
    if (e.path().extension() != ".md") continue;
    Result<std::string> text = ReadFileText(e.path().string());
    if (!text.ok()) continue;
    for (std::sregex_iterator m(text->begin(), text->end(), in_docs), end; m != end; ++m) uris.push_back(m->str());
  }
  std::sort(uris.begin(), uris.end());
  uris.erase(std::unique(uris.begin(), uris.end()), uris.end());
  Expect(uris.size() >= 4, "fewer than 4 URIs found");
  for (size_t i = 0; i < uris.size(); ++i) WriteSeed(out, "virtualcam_uri", "uri" + std::to_string(i), uris[i]);
}

int Main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: depthcap_fuzz_seeds OUT_DIR DOCS_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  const std::vector<PerformerFrame> frames = RenderPerformer();
  MatSeeds(out, frames);

  WriteSeed(out, "msr_skeleton", "performer_skeleton3D.txt", MsrSkeletonText(frames));
  Expect(ReadMsrSkeletons((out / "msr_skeleton/performer_skeleton3D.txt").string()).ok(), "skeleton seed refused");
  WriteSeed(out, "raw_u16", "performer_32x24.u16", RawCrop(frames[0].frame));
  Expect(ReadRawU16((out / "raw_u16/performer_32x24.u16").string(), kRawSeedWidth, kRawSeedHeight).ok(),
         "raw seed refused");

  const std::string bvh = BvhText(frames[0].truth);
  WriteSeed(out, "bvh", "performer.bvh", bvh);
  Expect(ParseBvh(bvh, "performer.bvh").ok(),
         "BVH seed refused: " + ParseBvh(bvh, "performer.bvh").status().ToString());

  ConfigSeeds(out);

  const DescriptorParams params;
  const std::string exported = ExportText(params, {PerformerMotion(frames, params)});
  WriteSeed(out, "db_import", "performer.txt", exported);
  Expect(ParseExportText(exported, "performer.txt").ok(),
         "db text seed refused: " + ParseExportText(exported, "performer.txt").status().ToString());

  UriSeeds(out, argv[2]);
  return failed ? 1 : 0;
}

}  // namespace
}  // namespace depthcap

int main(int argc, char** argv) { return depthcap::Main(argc, argv); }
