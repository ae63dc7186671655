// A structural check of MATLAB v5 files, done before libmatio reads them.
//
// libmatio does not report a truncated file: it returns the full-size variable,
// zero-filled after the cut. This check walks the file's top-level data elements and
// compares each element's declared size with the file's length, so a cut, a wrong
// header or a file that is not a MAT file at all gets a clear message instead.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

// OK when `bytes` is a MATLAB v5 file whose top-level elements all lie inside it.
// Messages start with `name` (the file's path).
Status CheckMatV5Structure(const std::string& name, const std::vector<uint8_t>& bytes);

}  // namespace depthcap
