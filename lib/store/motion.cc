#include "lib/store/motion.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstring>
#include <ctime>
#include <random>
#include <type_traits>

#include "lib/store/codec.h"
#include "lib/store/sha256.h"

namespace depthcap {
namespace {

// Writes n values' little-endian bytes at `out` and returns the end: a copy on a
// little-endian host (the layout in memory is the canonical one), byte by byte else.
template <typename T>
uint8_t* PutLittleEndian(uint8_t* out, const T* values, size_t n) {
  static_assert(sizeof(T) == 2 || sizeof(T) == 4);
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out, values, n * sizeof(T));
    return out + n * sizeof(T);
  } else {
    for (size_t i = 0; i < n; ++i) {
      std::conditional_t<sizeof(T) == 2, uint16_t, uint32_t> bits;  // the value's own width
      std::memcpy(&bits, values + i, sizeof(T));
      for (size_t b = 0; b < sizeof(T); ++b) *out++ = static_cast<uint8_t>(bits >> (8 * b));
    }
    return out;
  }
}

template <typename T>
uint8_t* PutOne(uint8_t* out, T v) {
  return PutLittleEndian(out, &v, 1);
}

// A skeleton as 15 x (x, y, z, u, v, confidence) float32: JointState is those six
// floats in that order, without padding (asserted), so the joints are one array.
uint8_t* PutSkeleton(uint8_t* out, const Skeleton& s) {
  static_assert(sizeof(JointState) == 6 * sizeof(float) && offsetof(JointState, position) == 0 &&
                offsetof(JointState, pixel) == 3 * sizeof(float) &&
                offsetof(JointState, confidence) == 5 * sizeof(float));
  static_assert(sizeof(s.joints) == kSkeletonBlobBytes);
  std::array<float, kJointCount * 6> values;
  std::memcpy(values.data(), s.joints.data(), sizeof values);
  return PutLittleEndian(out, values.data(), values.size());
}

// The statistics' bytes: pixel_count, the box's 4 x i32, 2 x f32, u16, 3 x f32.
constexpr size_t kStatsBytes = 4 + 4 * 4 + 2 * 4 + 2 + 3 * 4;

// One frame's canonical bytes (docs/database.md, ContentHash) into *out (resized).
void EncodeFrame(const MotionFrame& f, std::vector<uint8_t>* out) {
  const size_t k = f.descriptor.values.size();
  out->resize(8 + 2 * k + kSkeletonBlobBytes + kStatsBytes + 4 + kSkeletonBlobBytes + 4 + 2 * f.projection.size());
  uint8_t* p = out->data();
  p = PutOne(p, f.frame_index);
  p = PutOne(p, static_cast<uint32_t>(k));
  p = PutLittleEndian(p, f.descriptor.values.data(), k);
  p = PutSkeleton(p, f.skeleton);
  const StoredPersonStats& s = f.stats;
  p = PutOne(p, s.pixel_count);
  for (int32_t v : {s.min_u, s.min_v, s.max_u, s.max_v}) p = PutOne(p, static_cast<uint32_t>(v));
  p = PutOne(p, s.centroid_px.u);
  p = PutOne(p, s.centroid_px.v);
  p = PutOne(p, s.median_depth_mm);
  p = PutOne(p, s.centroid_mm.x);
  p = PutOne(p, s.centroid_mm.y);
  p = PutOne(p, s.centroid_mm.z);
  if (f.has_live) {
    p = std::copy_n("LIVE", 4, p);
    p = PutSkeleton(p, f.live);
  }
  if (!f.projection.empty()) {
    p = std::copy_n("PROJ", 4, p);
    p = PutLittleEndian(p, f.projection.data(), f.projection.size());
  }
  out->resize(static_cast<size_t>(p - out->data()));  // the upper bound, less what was not written
}

}  // namespace

size_t MotionDatabase::frame_count() const {
  size_t n = 0;
  for (const Motion& m : motions) n += m.frames.size();
  return n;
}

std::string ContentHash(const std::vector<MotionFrame>& frames, Sha256Code code) {
  Sha256 hash(code);
  std::vector<uint8_t> bytes;  // one frame's, the buffer reused
  for (const MotionFrame& f : frames) {
    EncodeFrame(f, &bytes);
    hash.Update(bytes.data(), bytes.size());
  }
  return hash.FinishHex();
}

std::string DatabaseIdentity(const DescriptorParams& params, const std::vector<Motion>& motions,
                             const std::string& joint_model_sha256) {
  std::vector<std::string> lines;
  lines.reserve(motions.size());
  for (const Motion& m : motions) {
    lines.push_back(m.uuid + " " + std::to_string(m.revision) + " " + m.content_hash + "\n");
  }
  std::sort(lines.begin(), lines.end());
  Sha256 hash;
  hash.Update(DescriptorParamsId(params) + "\n");
  for (const std::string& line : lines) hash.Update(line);
  if (!joint_model_sha256.empty()) hash.Update("joint_model " + joint_model_sha256 + "\n");
  return hash.FinishHex().substr(0, 16);
}

std::string NewUuid() {
  std::random_device device;
  uint8_t b[16];
  for (size_t i = 0; i < 16; i += 4) {
    const uint32_t r = device();
    for (size_t k = 0; k < 4; ++k) b[i + k] = static_cast<uint8_t>(r >> (8 * k));
  }
  b[6] = static_cast<uint8_t>((b[6] & 0x0f) | 0x40);  // version 4
  b[8] = static_cast<uint8_t>((b[8] & 0x3f) | 0x80);  // RFC 4122 variant
  const std::string hex = ToHex(b, 16);
  return hex.substr(0, 8) + "-" + hex.substr(8, 4) + "-" + hex.substr(12, 4) + "-" + hex.substr(16, 4) + "-" +
         hex.substr(20, 12);
}

std::string UtcNowIso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

}  // namespace depthcap
