// Tests that start threads waiting with time-outs end as skipped (exit 77, with the
// reason) in a cross build run under qemu-aarch64 user emulation: there a timed
// condition-variable wait (pthread_cond_clockwait) and libusb's event loop never
// return, so the test would hang until ctest's time-out. Natively they run.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace depthcap::testing {

inline void SkipTimedWaitsUnderQemu() {
#ifdef DEPTHCAP_TESTS_RUN_UNDER_EMULATOR
  std::printf("SKIPPED: timed waits never return under qemu-aarch64 user emulation (pthread_cond_clockwait, "
              "libusb's event loop); this test runs natively\n");
  std::fflush(stdout);
  std::_Exit(77);
#endif
}

}  // namespace depthcap::testing
