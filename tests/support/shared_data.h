// Access to the real recordings in ../shared/data for tests.
//
// The data sits beside the repository (never inside it). A clone without it still
// passes its tests: a test that needs the data calls SharedDataOrSkip(), which prints
// why and ends the test with exit code 77, which ctest reports as "Skipped".
#pragma once

#include <string>

namespace depthcap::testing {

// The shared data folder: $DEPTHCAP_SHARED_DATA if set, else <source>/../shared/data.
std::string SharedDataDir();

// The path of `relative` inside the shared data folder when it exists; otherwise
// prints "SKIPPED: <relative> not found ..." and exits the test process with 77.
std::string SharedDataOrSkip(const std::string& relative);

}  // namespace depthcap::testing
