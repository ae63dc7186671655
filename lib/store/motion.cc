#include "lib/store/motion.h"

#include <algorithm>
#include <ctime>
#include <random>

#include "lib/store/codec.h"
#include "lib/store/sha256.h"

namespace depthcap {
namespace {

// Appends one frame's canonical bytes (docs/database.md, ContentHash) to *out.
void AppendFrame(std::vector<uint8_t>* out, const MotionFrame& f) {
  AppendU32(out, f.frame_index);
  AppendU32(out, static_cast<uint32_t>(f.descriptor.values.size()));
  for (uint16_t v : f.descriptor.values) AppendU16(out, v);
  AppendSkeleton(out, f.skeleton);
  const StoredPersonStats& s = f.stats;
  AppendU32(out, s.pixel_count);
  for (int32_t v : {s.min_u, s.min_v, s.max_u, s.max_v}) AppendU32(out, static_cast<uint32_t>(v));
  AppendFloat(out, s.centroid_px.u);
  AppendFloat(out, s.centroid_px.v);
  AppendU16(out, s.median_depth_mm);
  AppendFloat(out, s.centroid_mm.x);
  AppendFloat(out, s.centroid_mm.y);
  AppendFloat(out, s.centroid_mm.z);
  if (f.has_live) {
    out->insert(out->end(), {'L', 'I', 'V', 'E'});
    AppendSkeleton(out, f.live);
  }
  if (!f.projection.empty()) {
    out->insert(out->end(), {'P', 'R', 'O', 'J'});
    for (uint16_t v : f.projection) AppendU16(out, v);
  }
}

}  // namespace

size_t MotionDatabase::frame_count() const {
  size_t n = 0;
  for (const Motion& m : motions) n += m.frames.size();
  return n;
}

std::string ContentHash(const std::vector<MotionFrame>& frames) {
  Sha256 hash;
  std::vector<uint8_t> bytes;  // one frame's, the buffer reused
  bytes.reserve(1024);
  for (const MotionFrame& f : frames) {
    bytes.clear();
    AppendFrame(&bytes, f);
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
