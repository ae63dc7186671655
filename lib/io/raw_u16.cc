#include "lib/io/raw_u16.h"

#include "lib/io/file_bytes.h"

namespace depthcap {

Result<DepthFrame> ReadRawU16(const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0) {
    return Status::InvalidArgument(path + ": frame size " + std::to_string(width) + "x" + std::to_string(height) +
                                   " is not a size");
  }
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  const size_t expected = static_cast<size_t>(width) * static_cast<size_t>(height) * 2;
  if (bytes->size() != expected) {
    return Status::Corruption(path + ": expected " + std::to_string(expected) + " bytes (" + std::to_string(width) +
                              "x" + std::to_string(height) + " little-endian uint16), found " +
                              std::to_string(bytes->size()));
  }
  DepthFrame frame(width, height, Intrinsics::KinectV1(width, height));
  const std::vector<uint8_t>& b = *bytes;
  for (size_t i = 0; i < frame.depth_mm.size(); ++i) {
    frame.depth_mm[i] = static_cast<uint16_t>(b[2 * i] | (b[2 * i + 1] << 8));
  }
  return frame;
}

}  // namespace depthcap
