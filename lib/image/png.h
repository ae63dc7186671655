// PNG encoding of RgbImage (8-bit RGB, no interlace), into memory: writing the bytes
// to a file is the caller's business (WriteFileAtomically in lib/io/file_bytes.h).
#pragma once

#include <cstdint>
#include <vector>

#include "lib/image/rgb_image.h"

namespace depthcap {

// REQUIRES: image.width > 0 and image.height > 0.
std::vector<uint8_t> EncodePng(const RgbImage& image);

}  // namespace depthcap
