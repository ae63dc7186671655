// The virtual camera's URIs: what a depthcap-virtual:// device plays.
//
//   depthcap-virtual://synthetic[?motion=high-wave&height=1750&seed=1&distance=2500&res=320x240
//                                 &people=1&scene=side-by-side&empty=0]
//   depthcap-virtual://bvh?file=PATH.bvh[&height=MM&seed=N&distance=MM&res=WxH&empty=S]
//   depthcap-virtual://msr?file=PATH.mat
//   depthcap-virtual://raw?dir=PATH         (a folder of 640x480 .u16 frames)
// Every kind also takes loop=0|1 (default 1: play forever; 0: end after the last
// frame) and fps=N (default: the recording's rate; synthetic and bvh: 30).
// synthetic also takes people=1..4 (default 1: the one performer alone) and
// scene=side-by-side|crossing|passing|mixed (lib/performer/scene.h; default by the
// count: side-by-side, crossing, mixed, mixed); motion and height are person 0's.
// synthetic and bvh take empty=S (0..60 s, default 0): the room with nobody in it for
// S seconds before the people come in, every loop (a camera started in an empty room).
// Values are percent-decoded (%26 for '&' in a path). See docs/virtual-camera.md.
//
// Thread-safety: values and pure functions.
#pragma once

#include <cstdint>
#include <string>

#include "lib/core/status.h"

namespace depthcap::virtualcam {

inline constexpr const char* kScheme = "depthcap-virtual://";
// The device OpenNI2 lists first: the synthetic performer with every default.
inline constexpr const char* kDefaultUri = "depthcap-virtual://synthetic";

enum class SourceKind { kSynthetic, kBvh, kMsr, kRaw };

struct VirtualCameraSpec {
  SourceKind kind = SourceKind::kSynthetic;
  std::string path;                   // file (bvh, msr) or folder (raw)
  std::string motion = "high_wave";   // synthetic: a lib/performer motion name
  double performer_height_mm = 1750;  // synthetic; bvh: 0 = as captured
  uint32_t seed = 1;                  // room and sensor noise (synthetic, bvh)
  double distance_mm = 2500;          // performer's distance from the camera (synthetic, bvh)
  int width = 320;                    // image size, pixels (synthetic, bvh)
  int height = 240;
  double fps = 0;  // 0 = the source's own rate
  bool loop = true;
  int people = 1;      // synthetic: performers in the scene, 1..4
  std::string scene;   // synthetic: a lib/performer scene layout; "" = the count's default
  double empty_s = 0;  // synthetic, bvh: seconds of the empty room before the people, 0..60
};

// True when `uri` starts with the virtual camera's scheme (it may still be invalid).
bool IsVirtualCameraUri(const std::string& uri);

// Parses a URI of the forms above. InvalidArgument naming the URI and the offending
// part for an unknown kind or key, a bad number, a missing file= / dir=, a people
// count outside 1..4 or a scene that is unknown or needs more people.
Result<VirtualCameraSpec> ParseVirtualCameraUri(const std::string& uri);

// The URI forms, one per line, for `depthcap devices` and error messages.
const char* VirtualCameraUriHelp();

}  // namespace depthcap::virtualcam
