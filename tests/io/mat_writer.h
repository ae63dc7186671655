// Writes small MATLAB v5 files with libmatio, for reader tests (the real recordings
// stay in ../shared/data; tests make their own).
#pragma once

#include <string>
#include <vector>

namespace depthcap::testing {

enum class MatKind { kDouble, kInt32 };

// Writes variable `name` with dims rows x cols x frames (column-major `values`),
// zlib-compressed as the MSR files are. Returns false if libmatio fails.
bool WriteMat(const std::string& path, const std::string& name, size_t rows, size_t cols,
              size_t frames, const std::vector<double>& values, MatKind kind = MatKind::kDouble);

// A fresh, empty folder under the system temp dir, unique per call.
std::string MakeTempDir();

}  // namespace depthcap::testing
