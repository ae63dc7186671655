// A structural check of MATLAB v5 files, done before libmatio reads them.
//
// libmatio does not report a truncated file (it returns the full-size variable,
// zero-filled after the cut), a data element shorter than its dimensions (the rest of
// the array is left uninitialised) or a corrupted zlib stream (it ignores the adler32
// check). This check walks the file's top-level data elements and
//   - compares each element's declared size with the file's length;
//   - inflates each compressed element whole with zlib (in pieces, never held in
//     memory): its stream must end (Z_STREAM_END, adler32 checked) exactly at the
//     element's end and inflate to exactly the one matrix element it declares;
//   - checks each matrix element's sub-elements (lib/io/mat_matrix.h): for numeric
//     arrays, that the data holds exactly as many values as the dimensions say.
// so a cut, a corrupted stream, a wrong header or a file that is not a MAT file at all
// gets a clear message instead.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lib/core/status.h"

namespace depthcap {

// OK when `bytes` is a MATLAB v5 file whose top-level elements all lie inside it and
// pass the checks above. Corruption otherwise; messages start with `name` (the file's
// path) and name the element, the variable and the counts that disagree.
Status CheckMatV5Structure(const std::string& name, const std::vector<uint8_t>& bytes);

}  // namespace depthcap
