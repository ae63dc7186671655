// Runs OpenCV serially in the contour and descriptor tests. findContours thresholds
// its input with a parallel loop on images this large; under qemu-aarch64 user-mode
// emulation OpenCV's worker threads stall (a 640x480 findContours takes minutes
// instead of milliseconds). The pipeline itself does not depend on the thread count;
// threads are the application's choice (app/ sets them).
#include <opencv2/core/utility.hpp>

namespace {

const bool kOpenCvSerial = [] {
  cv::setNumThreads(0);
  return true;
}();

}  // namespace
