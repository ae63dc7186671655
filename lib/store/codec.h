// Byte layouts of the BLOB columns and of the content hash input (docs/database.md).
// All little-endian, independent of the host.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lib/core/skeleton.h"
#include "lib/core/status.h"
#include "lib/descriptor/descriptor.h"
#include "lib/descriptor/projection.h"

namespace depthcap {

inline constexpr size_t kSkeletonBlobBytes = kJointCount * 6 * 4;
inline constexpr size_t kProjectionBlobBytes = kProjectionValues * 2;

// The bytes of a BLOB column as SQLite holds them (SqliteStatement::ColumnBlobView), or
// of a std::vector<uint8_t>.
using ByteSpan = std::span<const uint8_t>;

std::vector<uint8_t> EncodeDescriptor(const Descriptor& d);
// Corruption-free decode; false when the byte count is odd.
bool DecodeDescriptor(ByteSpan bytes, Descriptor* out);

// 15 joints x (x, y, z mm, u, v px, confidence) float32 LE.
std::vector<uint8_t> EncodeSkeleton(const Skeleton& s);
// The same bytes appended to *out.
void AppendSkeleton(std::vector<uint8_t>* out, const Skeleton& s);
// false unless bytes.size() == kSkeletonBlobBytes.
bool DecodeSkeleton(ByteSpan bytes, Skeleton* out);

// kProjectionValues x uint16 LE (UQ1.15), side then top.
std::vector<uint8_t> EncodeProjection(const std::vector<uint16_t>& values);
// false unless bytes.size() == kProjectionBlobBytes.
bool DecodeProjection(ByteSpan bytes, std::vector<uint16_t>* out);

void AppendU16(std::vector<uint8_t>* out, uint16_t v);
void AppendU32(std::vector<uint8_t>* out, uint32_t v);
void AppendFloat(std::vector<uint8_t>* out, float v);

}  // namespace depthcap
