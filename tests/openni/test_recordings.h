// Small generated recordings for the OpenNI2 tests: a folder of .u16 frames whose
// every pixel is known, and the virtual-camera URI that plays it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace depthcap::testing {

inline constexpr int kRawWidth = 640;   // ReadRawU16's default size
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

namespace depthcap::testing {

// Ends the test as skipped (exit 77, with the reason) in a cross build whose tests
// ctest runs under qemu-aarch64 user emulation (CMAKE_CROSSCOMPILING_EMULATOR): there,
// a process streaming from OpenNI2 hangs inside glibc's first pthread_create after
// OpenNI2 loads its drivers, before the clone system call. Natively these tests run.
void SkipStreamingUnderQemu();

}  // namespace depthcap::testing
