// DepthFrame: one depth image as every pipeline stage sees it, and the camera
// intrinsics that turn its pixels into 3D points.
//
// Coordinates (the project's camera frame, used everywhere):
//   image: u to the right, v downward, pixel centres at integer (u, v);
//   3D, millimetres: X to the image's right, Y up, Z away from the camera (depth).
//   X = (u - cx) * Z / fx,  Y = (cy - v) * Z / fy.
// Kinect-class images are mirrored: a person facing the camera has their right hand
// on the image's right (+X).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace depthcap {

// Pinhole intrinsics in pixels for the frame's own resolution.
struct Intrinsics {
  double fx = 0;  // focal length, pixels
  double fy = 0;
  double cx = 0;  // principal point, pixels
  double cy = 0;

  // Kinect v1 depth camera at the given resolution: f = 285 px and principal point
  // (160, 121) at 320x240 as fitted on MSR Action3D, scaled for other sizes.
  static Intrinsics KinectV1(int width, int height);
};

struct Point3 {
  float x = 0;  // mm
  float y = 0;  // mm
  float z = 0;  // mm
};

struct Point2 {
  float u = 0;  // pixels
  float v = 0;  // pixels
};

// Projects a 3D point (mm, Z > 0) to the image; REQUIRES: p.z > 0. Inline: the
// pipeline calls these per pixel.
inline Point2 Project(const Intrinsics& k, const Point3& p) {
  Point2 q;
  q.u = static_cast<float>(k.cx + k.fx * p.x / p.z);
  q.v = static_cast<float>(k.cy - k.fy * p.y / p.z);
  return q;
}

// Lifts pixel (u, v) at depth z_mm to a 3D point in mm.
inline Point3 Unproject(const Intrinsics& k, float u, float v, float z_mm) {
  Point3 p;
  p.x = static_cast<float>((u - k.cx) * z_mm / k.fx);
  p.y = static_cast<float>((k.cy - v) * z_mm / k.fy);
  p.z = z_mm;
  return p;
}

struct DepthFrame {
  int width = 0;
  int height = 0;
  // Row-major, width*height samples. Unit: millimetre. 0 = no reading (too near, too
  // far, shadow or absorbed); any other value is a measured distance along Z.
  std::vector<uint16_t> depth_mm;
  // Capture time, microseconds on a monotonic clock (for recordings: from the first
  // frame, at the recording's frame rate).
  int64_t capture_time_us = 0;
  // Frame number from the source, counting from 0 (recordings) or as the device says.
  uint64_t frame_number = 0;
  Intrinsics intrinsics;

  DepthFrame() = default;
  DepthFrame(int w, int h, const Intrinsics& k)
      : width(w), height(h), depth_mm(static_cast<size_t>(w) * static_cast<size_t>(h), 0), intrinsics(k) {}

  bool empty() const { return width <= 0 || height <= 0; }
  size_t index(int u, int v) const {
    return static_cast<size_t>(v) * static_cast<size_t>(width) + static_cast<size_t>(u);
  }
  uint16_t at(int u, int v) const { return depth_mm[index(u, v)]; }
  uint16_t& at(int u, int v) { return depth_mm[index(u, v)]; }
};

// The pipeline's working resolution: every stage (segmentation, descriptors, the
// skeletons, the projections) runs on frames at most this wide, whatever the camera
// gives, so a frame's cost follows the person rather than the image and the joint
// model's pixel*mm probe offsets mean what they meant in training (320x240, f = 285 px).
inline constexpr int kWorkingWidth = 320;

// `frame` with every second row and column (pixel (2u, 2v) becomes (u, v): the same
// measured depth, never a blend across an edge), intrinsics halved to match
// (fx/2, fy/2, cx/2, cy/2: pixel centre 2u lands on u). Odd sizes drop the last
// column or row. REQUIRES: width >= 2 and height >= 2.
DepthFrame HalveResolution(const DepthFrame& frame);

// `frame` itself when at most kWorkingWidth wide (or empty, or its sample count is not
// width x height: the stages then report it); otherwise halved (into
// *scratch, whose storage is reused) until it is.
const DepthFrame& AtWorkingResolution(const DepthFrame& frame, DepthFrame* scratch);

}  // namespace depthcap
