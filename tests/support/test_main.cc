// The Catch2 main shared by every depthcap test binary.
//
// OpenCV runs serially in tests: under qemu-aarch64 user-mode emulation its worker
// threads stall (a 640x480 findContours took minutes instead of milliseconds). No
// result depends on the thread count; threads are the application's choice.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <opencv2/core/utility.hpp>

int main(int argc, char* argv[]) {
  cv::setNumThreads(0);
  return Catch::Session().run(argc, argv);
}
