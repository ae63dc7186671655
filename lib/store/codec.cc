#include "lib/store/codec.h"

#include <cstring>

namespace depthcap {
namespace {

uint32_t ReadU32(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

float ReadFloat(const uint8_t* p) {
  const uint32_t bits = ReadU32(p);
  float v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// Little-endian u16s, the layout of descriptors and projections.
std::vector<uint8_t> EncodeU16s(const std::vector<uint16_t>& values) {
  std::vector<uint8_t> out;
  out.reserve(values.size() * 2);
  for (uint16_t v : values) AppendU16(&out, v);
  return out;
}

// REQUIRES: bytes.size() is even.
void DecodeU16s(ByteSpan bytes, std::vector<uint16_t>* out) {
  out->resize(bytes.size() / 2);
  uint16_t* v = out->data();
  for (size_t i = 0; i < out->size(); ++i) v[i] = static_cast<uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
}

}  // namespace

void AppendU16(std::vector<uint8_t>* out, uint16_t v) {
  out->push_back(static_cast<uint8_t>(v & 0xff));
  out->push_back(static_cast<uint8_t>(v >> 8));
}

void AppendU32(std::vector<uint8_t>* out, uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out->push_back(static_cast<uint8_t>((v >> shift) & 0xff));
}

void AppendFloat(std::vector<uint8_t>* out, float v) {
  uint32_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  AppendU32(out, bits);
}

std::vector<uint8_t> EncodeDescriptor(const Descriptor& d) { return EncodeU16s(d.values); }

bool DecodeDescriptor(ByteSpan bytes, Descriptor* out) {
  if (bytes.size() % 2 != 0) return false;
  DecodeU16s(bytes, &out->values);
  return true;
}

std::vector<uint8_t> EncodeProjection(const std::vector<uint16_t>& values) { return EncodeU16s(values); }

bool DecodeProjection(ByteSpan bytes, std::vector<uint16_t>* out) {
  if (bytes.size() != kProjectionBlobBytes) return false;
  DecodeU16s(bytes, out);
  return true;
}

void AppendSkeleton(std::vector<uint8_t>* out, const Skeleton& s) {
  for (const JointState& j : s.joints) {
    for (float v : {j.position.x, j.position.y, j.position.z, j.pixel.u, j.pixel.v, j.confidence}) AppendFloat(out, v);
  }
}

std::vector<uint8_t> EncodeSkeleton(const Skeleton& s) {
  std::vector<uint8_t> out;
  out.reserve(kSkeletonBlobBytes);
  AppendSkeleton(&out, s);
  return out;
}

bool DecodeSkeleton(ByteSpan bytes, Skeleton* out) {
  if (bytes.size() != kSkeletonBlobBytes) return false;
  const uint8_t* p = bytes.data();
  for (JointState& j : out->joints) {
    j.position = {ReadFloat(p), ReadFloat(p + 4), ReadFloat(p + 8)};
    j.pixel = {ReadFloat(p + 12), ReadFloat(p + 16)};
    j.confidence = ReadFloat(p + 20);
    p += 24;
  }
  return true;
}

}  // namespace depthcap
