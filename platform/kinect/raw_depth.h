// The Kinect v1's raw 11-bit depth (disparity shift) and millimetres, both ways.
//
// The conversion is libfreenect's own (src/registration.c, freenect_raw_to_mm, the
// table behind its FREENECT_DEPTH_MM mode), written here from its formula:
//
//   x  = (raw - 4 * const_shift) / 4 - 0.375          shift, in sensor pixels
//   m  = x * reference_pixel_size                     shift on the zero plane
//   mm = 10 * (m * reference_distance / (dcmos_emitter_dist - m) + reference_distance)
//
// with the device's zero-plane parameters (read from a real Kinect by libfreenect;
// the nominal ones below where none can be read, as under fakenect). Like
// libfreenect, the result is truncated to whole mm. Raw 2047 is "no reading"; a
// result outside (0, 10000) mm is reported as 0 (no depth) rather than clamped.
//
// The focal length follows from the same parameters (libfreenect's
// freenect_camera_to_world): f = reference_distance / (2 * reference_pixel_size) px
// at 640x480, 570.3 px for the nominal values; the principal point is the centre.
//
// Thread-safety: values and pure functions.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace depthcap::kinect {

inline constexpr int kWidth = 640;
inline constexpr int kHeight = 480;
inline constexpr int kFps = 30;
inline constexpr uint16_t kRawNoReading = 2047;
inline constexpr uint16_t kMaxDepthMm = 10000;  // exclusive: libfreenect's FREENECT_DEPTH_MM_MAX_VALUE

// The zero-plane parameters of one Kinect (units as libfreenect reports them).
struct DepthParameters {
  double dcmos_emitter_dist_cm = 7.5;    // IR camera to IR emitter
  double reference_distance_mm = 120.0;  // zero-plane distance
  double reference_pixel_size_mm = 0.1052;
  double const_shift = 200.0;  // raw shift of the zero plane, / 4

  // The values OpenNI's Kinect support and libfreenect's OpenNI2 driver use when a
  // device reports none (OpenNI2-FreenectDriver/src/DepthStream.hpp).
  static DepthParameters Nominal() { return {}; }
};

// mm for every raw value 0..2047 (index kRawNoReading and out-of-range values: 0).
using RawToMmTable = std::array<uint16_t, 2048>;
RawToMmTable MakeRawToMmTable(const DepthParameters& p);

// The raw value whose table entry is nearest to `mm` (the inverse a fakenect dump
// writer needs); kRawNoReading for 0 and for depths no raw value reaches.
// REQUIRES: `table` from MakeRawToMmTable (increasing over its valid entries).
uint16_t MmToRaw(const RawToMmTable& table, uint16_t mm);

// Half the spacing of the table around `mm`: the largest error the 11-bit
// quantisation causes at that depth, whole mm rounded up (0 for no depth).
uint16_t QuantisationErrorMm(const RawToMmTable& table, uint16_t mm);

// MmToRaw and QuantisationErrorMm of every depth 0..65535, computed once from one
// table: a frame then costs one load per pixel (each function alone searches the
// table, which for 640x480 pixels takes seconds).
class MmToRawLookup {
 public:
  explicit MmToRawLookup(const RawToMmTable& table);
  uint16_t Raw(uint16_t mm) const { return raw_[mm]; }
  uint16_t ErrorMm(uint16_t mm) const { return error_mm_[mm]; }

 private:
  std::vector<uint16_t> raw_;       // 65536 entries
  std::vector<uint16_t> error_mm_;  // 65536 entries
};

// Focal length in pixels at 640x480 (see above).
double FocalLengthPx(const DepthParameters& p);

}  // namespace depthcap::kinect
