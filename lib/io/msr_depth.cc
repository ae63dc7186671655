// MSR Action3D depth (.mat) through libmatio: the one place matio's results become a
// Status.
#include <matio.h>

#include <cmath>
#include <memory>

#include "lib/io/file_bytes.h"
#include "lib/io/mat_structure.h"
#include "lib/io/msr_action3d.h"

namespace depthcap {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

Status CheckDepthVariable(const std::string& path, const matvar_t* var) {
  if (var->class_type != MAT_C_DOUBLE || var->data_type != MAT_T_DOUBLE || var->isComplex) {
    return Status::Corruption(path + ": variable 'depth' is not a real double array (class " +
                              std::to_string(static_cast<int>(var->class_type)) + ")");
  }
  if (var->rank != 2 && var->rank != 3) {
    return Status::Corruption(path + ": variable 'depth' has rank " + std::to_string(var->rank) +
                              ", expected rows x columns x frames");
  }
  if (var->dims[0] != static_cast<size_t>(kMsrHeight) || var->dims[1] != static_cast<size_t>(kMsrWidth)) {
    return Status::Corruption(path + ": variable 'depth' is " + std::to_string(var->dims[0]) + " x " +
                              std::to_string(var->dims[1]) + ", expected 240 x 320 per frame");
  }
  if (var->data == nullptr) return Status::Corruption(path + ": variable 'depth' holds no data");
  return Status::Ok();
}

// Converts MATLAB's column-major rows x columns x frames doubles into frames of mm.
Result<DepthSequence> ConvertFrames(const std::string& path, const matvar_t* var) {
  const size_t frames = var->rank == 3 ? var->dims[2] : 1;
  if (frames == 0) return Status::Corruption(path + ": variable 'depth' has no frames");
  const double* values = static_cast<const double*>(var->data);
  const double mm_per_unit = 1000.0 / kMsrDepthUnitsPerMetre;
  const size_t plane = static_cast<size_t>(kMsrWidth) * kMsrHeight;
  DepthSequence seq;
  seq.source = path;
  seq.fps = kMsrFps;
  seq.frames.reserve(frames);
  for (size_t t = 0; t < frames; ++t) {
    DepthFrame frame(kMsrWidth, kMsrHeight, Intrinsics::KinectV1(kMsrWidth, kMsrHeight));
    frame.frame_number = t;
    frame.capture_time_us = static_cast<int64_t>(std::llround(static_cast<double>(t) * 1e6 / kMsrFps));
    for (int c = 0; c < kMsrWidth; ++c) {
      for (int r = 0; r < kMsrHeight; ++r) {
        const double v = values[t * plane + static_cast<size_t>(c) * kMsrHeight + static_cast<size_t>(r)];
        const double mm = v * mm_per_unit;
        if (!std::isfinite(v) || mm < 0 || mm > 65535) {
          return Status::Corruption(path + ": frame " + std::to_string(t) + " row " + std::to_string(r) + " column " +
                                    std::to_string(c) + " holds " + std::to_string(v) + ", which is not a depth");
        }
        frame.at(c, r) = static_cast<uint16_t>(std::lround(mm));
      }
    }
    seq.frames.push_back(std::move(frame));
  }
  return seq;
}

}  // namespace

Result<DepthSequence> ReadMsrDepth(const std::string& path) {
  Result<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.status();
  DEPTHCAP_RETURN_IF_ERROR(CheckMatV5Structure(path, *bytes));

  std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY));
  if (!mat) return Status::Corruption(path + ": libmatio cannot open it as a MATLAB file");
  std::unique_ptr<matvar_t, VarFreer> var(Mat_VarRead(mat.get(), "depth"));
  if (!var) return Status::Corruption(path + ": no readable variable named 'depth'");
  DEPTHCAP_RETURN_IF_ERROR(CheckDepthVariable(path, var.get()));
  return ConvertFrames(path, var.get());
}

}  // namespace depthcap
