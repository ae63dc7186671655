#include "tests/support/mat_writer.h"

#include <matio.h>
#include <unistd.h>
#include <zlib.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace depthcap::testing {

bool WriteMat(const std::string& path, const std::string& name, size_t rows, size_t cols, size_t frames,
              const std::vector<double>& values, MatKind kind) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (mat == nullptr) return false;
  size_t dims[3] = {rows, cols, frames};
  std::vector<int32_t> ints(values.begin(), values.end());
  void* data = kind == MatKind::kDouble ? static_cast<void*>(const_cast<double*>(values.data()))
                                        : static_cast<void*>(ints.data());
  matvar_t* var =
      Mat_VarCreate(name.c_str(), kind == MatKind::kDouble ? MAT_C_DOUBLE : MAT_C_INT32,
                    kind == MatKind::kDouble ? MAT_T_DOUBLE : MAT_T_INT32, 3, dims, data, MAT_F_DONT_COPY_DATA);
  bool ok = var != nullptr && Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB) == 0;
  if (var != nullptr) Mat_VarFree(var);
  Mat_Close(mat);
  return ok;
}

namespace {

// Writes `var` (owned: freed here); false when it is null or the write fails.
bool WriteOwned(mat_t* mat, matvar_t* var, matio_compression compression = MAT_COMPRESSION_ZLIB) {
  const bool ok = var != nullptr && Mat_VarWrite(mat, var, compression) == 0;
  if (var != nullptr) Mat_VarFree(var);
  return ok;
}

matvar_t* Scalar(const char* name, double value) {
  size_t dims[2] = {1, 1};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &value, 0);
}

}  // namespace

bool WriteMatWithExtras(const std::string& path, double depth) {
  mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
  if (mat == nullptr) return false;
  bool ok = true;
  char text[] = "recorded by a test";
  size_t text_dims[2] = {1, sizeof text - 1};
  // Plain: libmatio 1.5.23's compressed char element declares 16 bytes more than its
  // stream holds (sized as if each character took 2 bytes), a cut the check refuses.
  ok &= WriteOwned(mat, Mat_VarCreate("note", MAT_C_CHAR, MAT_T_UINT8, 2, text_dims, text, 0), MAT_COMPRESSION_NONE);
  size_t cell_dims[2] = {1, 2};
  matvar_t* cell = Mat_VarCreate("pair", MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0);
  if (cell != nullptr) {
    Mat_VarSetCell(cell, 0, Scalar("", 1.0));
    Mat_VarSetCell(cell, 1, Scalar("", 2.0));
  }
  ok &= WriteOwned(mat, cell);
  const char* fields[2] = {"subject", "take"};
  size_t struct_dims[2] = {1, 3};
  matvar_t* info = Mat_VarCreateStruct("info", 2, struct_dims, fields, 2);
  if (info != nullptr) {
    for (size_t i = 0; i < 3; ++i) {
      Mat_VarSetStructFieldByName(info, "subject", i, Scalar("subject", static_cast<double>(i)));
      Mat_VarSetStructFieldByName(info, "take", i, Scalar("take", 1.0));
    }
  }
  ok &= WriteOwned(mat, info);
  // A 4 x 5 sparse matrix with two entries: (1, 0) = 3 and (2, 4) = 7.
  mat_uint32_t ir[2] = {1, 2};
  mat_uint32_t jc[6] = {0, 1, 1, 1, 1, 2};
  double values[2] = {3.0, 7.0};
  mat_sparse_t sparse{};
  sparse.nzmax = 2, sparse.ir = ir, sparse.nir = 2, sparse.jc = jc, sparse.njc = 6;
  sparse.ndata = 2, sparse.data = values;
  size_t sparse_dims[2] = {4, 5};
  ok &= WriteOwned(mat, Mat_VarCreate("mask", MAT_C_SPARSE, MAT_T_DOUBLE, 2, sparse_dims, &sparse, 0));
  std::vector<double> plane(240 * 320, depth);
  size_t depth_dims[3] = {240, 320, 1};
  ok &= WriteOwned(mat, Mat_VarCreate("depth", MAT_C_DOUBLE, MAT_T_DOUBLE, 3, depth_dims, plane.data(), 0));
  Mat_Close(mat);
  return ok;
}

namespace {

void Put32(std::vector<uint8_t>* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

void PadTo8(std::vector<uint8_t>* out) {
  while (out->size() % 8 != 0) out->push_back(0);
}

// One sub-element: tag, data, padding (never the small form).
void PutElement(std::vector<uint8_t>* out, uint32_t type, const std::vector<uint8_t>& data) {
  const std::vector<uint8_t> element = SubElement(type, data);
  out->insert(out->end(), element.begin(), element.end());
}

std::vector<uint8_t> MatrixElement(const CraftedVariable& var) {
  std::vector<uint8_t> content;
  std::vector<uint8_t> flags;
  Put32(&flags, var.array_class);
  Put32(&flags, 0);
  PutElement(&content, 6, flags);  // miUINT32
  std::vector<uint8_t> dims;
  for (int32_t d : var.dims) Put32(&dims, static_cast<uint32_t>(d));
  PutElement(&content, 5, dims);                                                    // miINT32
  PutElement(&content, 1, std::vector<uint8_t>(var.name.begin(), var.name.end()));  // miINT8
  if (var.body) {
    content.insert(content.end(), var.body->begin(), var.body->end());
  } else {
    PutElement(&content, var.data_type, var.data);
  }
  std::vector<uint8_t> element;
  Put32(&element, 14);  // miMATRIX
  Put32(&element, static_cast<uint32_t>(content.size()));
  element.insert(element.end(), content.begin(), content.end());
  return element;
}

}  // namespace

std::vector<uint8_t> SubElement(uint32_t type, const std::vector<uint8_t>& data) {
  std::vector<uint8_t> out;
  Put32(&out, type);
  Put32(&out, static_cast<uint32_t>(data.size()));
  out.insert(out.end(), data.begin(), data.end());
  PadTo8(&out);
  return out;
}

std::vector<uint8_t> CraftMat(const CraftedVariable& var, Compression compression) {
  std::vector<uint8_t> out(128, ' ');
  const char text[] = "MATLAB 5.0 MAT-file, crafted by depthcap's tests";
  std::memcpy(out.data(), text, sizeof text - 1);
  out[124] = 0x00;  // version 0x0100
  out[125] = 0x01;
  out[126] = 'I';
  out[127] = 'M';
  const std::vector<uint8_t> matrix = MatrixElement(var);
  if (compression == Compression::kNone) {
    out.insert(out.end(), matrix.begin(), matrix.end());
    return out;
  }
  uLongf packed_size = compressBound(static_cast<uLong>(matrix.size()));
  std::vector<uint8_t> packed(packed_size);
  compress2(packed.data(), &packed_size, matrix.data(), static_cast<uLong>(matrix.size()),
            compression == Compression::kStored ? 0 : Z_DEFAULT_COMPRESSION);
  packed.resize(packed_size);
  Put32(&out, 15);  // miCOMPRESSED
  Put32(&out, static_cast<uint32_t>(packed.size()));
  out.insert(out.end(), packed.begin(), packed.end());
  return out;
}

std::vector<uint8_t> Uint16Bytes(const std::vector<uint16_t>& values) {
  std::vector<uint8_t> out;
  for (uint16_t v : values) {
    out.push_back(static_cast<uint8_t>(v & 0xff));
    out.push_back(static_cast<uint8_t>(v >> 8));
  }
  return out;
}

std::vector<uint8_t> DoubleBytes(const std::vector<double>& values) {
  std::vector<uint8_t> out;
  for (double v : values) {
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) out.push_back(static_cast<uint8_t>(bits >> (8 * i)));
  }
  return out;
}

bool WriteBytes(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(f);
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
