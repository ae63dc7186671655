// Small generated recordings for the OpenNI2 tests: a folder of .u16 frames whose
// every pixel is known, and the virtual-camera URI that plays it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace depthcap::testing {

inline constexpr int kRawWidth = 640;  // ReadRawU16's default size
inline constexpr int kRawHeight = 480;

// Depth (mm) of pixel (u, v) in generated frame `i`: a person-sized block moving
// right one step per frame over a gradient, zeros around.
uint16_t GeneratedDepth(int i, int u, int v);

// Writes `frames` generated frames as DIR/frame_000.u16 ... into a fresh temp
// folder and returns the folder.
std::string WriteGeneratedFrames(int frames);

// "depthcap-virtual://raw?dir=<dir>" plus `extra` ("&loop=0").
std::string RawUri(const std::string& dir, const std::string& extra = "");

}  // namespace depthcap::testing
