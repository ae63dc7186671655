// depthcap inspect RECORDING --frame N --png OUT.png
// (RECORDING: an MSR .mat, .u16 frames, an .oni file or a virtual-camera URI)
//
// Runs every per-frame stage on one frame of a recording and draws what each did:
// the depth image, the person's mask (tinted) and outline, the M resampled contour
// points, and the morphological skeleton. Prints the stages' figures on stdout. A frame
// wider than 320 is shown at the working resolution, as the pipeline sees it
// (AtWorkingResolution, lib/core/depth_frame.h).
#include <cstdio>
#include <string>
#include <vector>

#include "app/depthcap/args.h"
#include "app/depthcap/command.h"
#include "lib/contour/contour.h"
#include "lib/descriptor/descriptor.h"
#include "lib/image/png.h"
#include "lib/image/rgb_image.h"
#include "lib/io/recording.h"
#include "lib/segment/segment.h"
#include "lib/skeleton/morphological_skeleton.h"
#include "platform/fs/atomic_file.h"
#include "platform/openni/oni_recording.h"

namespace depthcap::app {
namespace {

constexpr Rgb kMaskTint{40, 120, 255};
constexpr Rgb kOutline{0, 200, 255};
constexpr Rgb kContour{255, 220, 0};
constexpr Rgb kBone{255, 60, 60};
constexpr Rgb kJoint{255, 255, 255};

// Pairs of joints drawn as bones.
constexpr Joint kBones[][2] = {
    {Joint::kHead, Joint::kNeck},
    {Joint::kNeck, Joint::kTorso},
    {Joint::kNeck, Joint::kLeftShoulder},
    {Joint::kLeftShoulder, Joint::kLeftElbow},
    {Joint::kLeftElbow, Joint::kLeftHand},
    {Joint::kNeck, Joint::kRightShoulder},
    {Joint::kRightShoulder, Joint::kRightElbow},
    {Joint::kRightElbow, Joint::kRightHand},
    {Joint::kTorso, Joint::kLeftHip},
    {Joint::kLeftHip, Joint::kLeftKnee},
    {Joint::kLeftKnee, Joint::kLeftFoot},
    {Joint::kTorso, Joint::kRightHip},
    {Joint::kRightHip, Joint::kRightKnee},
    {Joint::kRightKnee, Joint::kRightFoot},
};

void DrawSkeleton(RgbImage* img, const Skeleton& s, float scale) {
  for (const auto& bone : kBones) {
    const JointState& a = s[bone[0]];
    const JointState& b = s[bone[1]];
    if (a.confidence <= 0 || b.confidence <= 0) continue;
    DrawLine(img, a.pixel.u * scale, a.pixel.v * scale, b.pixel.u * scale, b.pixel.v * scale, kBone);
  }
  for (const JointState& j : s.joints) {
    if (j.confidence > 0) DrawDisc(img, j.pixel.u * scale, j.pixel.v * scale, 2, kJoint);
  }
}

void PrintSegmentation(const Segmentation& seg) {
  const PersonStats& st = seg.stats;
  std::printf("segment: %zu px, box (%d,%d)-(%d,%d), median depth %u mm, threshold %u mm (%s), floor %s\n",
              st.pixel_count, st.min_u, st.min_v, st.max_u, st.max_v, st.median_depth_mm, seg.threshold_mm,
              seg.background_split ? "split used" : "no background: split not used",
              seg.floor_removed ? "removed" : "none found");
}

void PrintDescriptor(const Result<Descriptor>& d, const DescriptorParams& params) {
  if (!d.ok()) {
    std::printf("descriptor: none (%s)\n", d.status().ToString().c_str());
    return;
  }
  std::printf("descriptor %s:", DescriptorParamsId(params).c_str());
  for (uint16_t v : d->values) std::printf(" %.3f", v / 32768.0);
  std::printf("\n");
}

void PrintSkeleton(const Result<Skeleton>& s) {
  if (!s.ok()) {
    std::printf("skeleton: none (%s)\n", s.status().ToString().c_str());
    return;
  }
  for (size_t i = 0; i < kJointCount; ++i) {
    const JointState& j = s->joints[i];
    std::printf("  %-10s  x %7.0f  y %7.0f  z %7.0f mm  (u %5.1f v %5.1f)  confidence %.2f\n",
                std::string(JointName(static_cast<Joint>(i))).c_str(), j.position.x, j.position.y, j.position.z,
                j.pixel.u, j.pixel.v, j.confidence);
  }
}

int RunInspect(const std::vector<std::string>& args) {
  ArgParser p("inspect", args);
  if (p.HelpRequested()) {
    std::printf(
        "usage: depthcap inspect RECORDING [--frame N] [--png OUT.png]\n"
        "  RECORDING  an MSR .mat sequence, a .u16 frame, a folder of .u16 frames, an\n"
        "             OpenNI2 .oni file or a depthcap-virtual:// camera URI\n"
        "  --frame N  which frame, from 0 (default 0)\n"
        "  --png F    write the picture to F (default: inspect.png)\n");
    return 0;
  }
  const long frame_index = p.IntOption("--frame", 0);
  const std::string png_path = p.Option("--png", "inspect.png");
  if (!p.Finish(1, 1)) return 2;
  const std::string recording = p.Positionals()[0];

  Result<DepthSequence> seq = IsOpenNiRecording(recording)
                                  ? ReadOpenNiRecording(recording, static_cast<int>(frame_index) + 1)
                                  : ReadRecording(recording);
  if (!seq.ok()) {
    std::fprintf(stderr, "depthcap inspect: %s\n", seq.status().ToString().c_str());
    return 1;
  }
  if (frame_index < 0 || static_cast<size_t>(frame_index) >= seq->frames.size()) {
    std::fprintf(stderr, "depthcap inspect: %s has frames 0..%zu; there is no frame %ld\n", recording.c_str(),
                 seq->frames.size() - 1, frame_index);
    return 2;
  }
  const DepthFrame& recorded = seq->frames[static_cast<size_t>(frame_index)];
  DepthFrame working;
  const DepthFrame& frame = AtWorkingResolution(recorded, &working);  // what the pipeline works on
  std::printf("frame %ld of %s: %dx%d", frame_index, recording.c_str(), recorded.width, recorded.height);
  if (&frame != &recorded) std::printf(", at the working resolution %dx%d", frame.width, frame.height);
  std::printf("\n");

  const int scale = frame.width <= 320 ? 2 : 1;
  RgbImage picture = DepthToImage(frame);
  Result<Segmentation> seg = SegmentPerson(frame);
  if (seg.ok()) {
    PrintSegmentation(*seg);
    OverlayMask(&picture, seg->mask, kMaskTint, kOutline);
  } else {
    std::printf("segment: no person (%s)\n", seg.status().ToString().c_str());
  }
  picture = Enlarge(picture, scale);
  if (seg.ok()) {
    const DescriptorParams params;
    Result<Contour> contour = ExtractContour(seg->mask, params.sample_count);
    if (contour.ok()) {
      const float q8 = static_cast<float>(scale) / 256.0f;
      for (const auto& pt : contour->points)
        DrawDisc(&picture, static_cast<float>(pt.x) * q8, static_cast<float>(pt.y) * q8, 1, kContour);
      std::printf("contour: %zu points\n", contour->points.size());
      PrintDescriptor(FourierDescriptor(contour->points, params), params);
    } else {
      std::printf("contour: none (%s)\n", contour.status().ToString().c_str());
    }
    Result<Skeleton> skeleton = MorphologicalSkeleton(frame, seg->mask);
    PrintSkeleton(skeleton);
    if (skeleton.ok()) DrawSkeleton(&picture, *skeleton, static_cast<float>(scale));
  }
  const Status written = WriteFileAtomically(png_path, EncodePng(picture));
  if (!written.ok()) {
    std::fprintf(stderr, "depthcap inspect: %s\n", written.ToString().c_str());
    return 1;
  }
  std::printf("picture: %s (%dx%d)\n", png_path.c_str(), picture.width, picture.height);
  return 0;
}

const CommandRegistration kInspect{"inspect", "RECORDING [--frame N] [--png OUT.png]",
                                   "draw what each stage did on one frame of a recording", RunInspect, Help::kOwn};

}  // namespace
}  // namespace depthcap::app
