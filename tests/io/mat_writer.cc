#include "tests/io/mat_writer.h"

#include <matio.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>

namespace depthcap::testing {

bool WriteMat(const std::string& path, const std::string& name, size_t rows, size_t cols,
              size_t frames, const std::vector<double>& values, MatKind kind) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (mat == nullptr) return false;
  size_t dims[3] = {rows, cols, frames};
  std::vector<int32_t> ints(values.begin(), values.end());
  void* data = kind == MatKind::kDouble ? static_cast<void*>(const_cast<double*>(values.data()))
                                        : static_cast<void*>(ints.data());
  matvar_t* var = Mat_VarCreate(name.c_str(), kind == MatKind::kDouble ? MAT_C_DOUBLE : MAT_C_INT32,
                                kind == MatKind::kDouble ? MAT_T_DOUBLE : MAT_T_INT32, 3, dims, data,
                                MAT_F_DONT_COPY_DATA);
  bool ok = var != nullptr && Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB) == 0;
  if (var != nullptr) Mat_VarFree(var);
  Mat_Close(mat);
  return ok;
}

std::string MakeTempDir() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("depthcap-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace depthcap::testing
