#include "platform/kinect/fakenect_dump.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "platform/fs/atomic_file.h"

namespace depthcap::kinect {
namespace {

constexpr char kDepthHeader[] = "P5 640 480 65535\n";
constexpr size_t kDepthBytes = static_cast<size_t>(kWidth) * kHeight * 2;
constexpr size_t kColourBytes = static_cast<size_t>(kWidth) * kHeight * 3;
constexpr size_t kLongestHeader = 64;

std::vector<uint8_t> DepthFileBytes(const DepthFrame& frame, const MmToRawLookup& lookup) {
  std::vector<uint8_t> bytes(kDepthHeader, kDepthHeader + sizeof kDepthHeader - 1);
  bytes.reserve(bytes.size() + kDepthBytes);
  for (const uint16_t mm : frame.depth_mm) {
    const uint16_t raw = lookup.Raw(mm);
    bytes.push_back(static_cast<uint8_t>(raw & 0xFF));  // libfreenect's byte order: little-endian
    bytes.push_back(static_cast<uint8_t>(raw >> 8));
  }
  return bytes;
}

// A frame file in one piece: written beside, then renamed (not flushed to disk one by
// one: INDEX.txt, written last and flushed, is what makes the dump complete).
Status WriteFrameFile(const std::string& path, const std::vector<uint8_t>& bytes) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      return Status::IOError(path + ": cannot write the frame");
    }
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) return Status::IOError(path + ": cannot write the frame: " + ec.message());
  return Status::Ok();
}

// The first line of a PGM/PPM file and its length with the newline; 0 when the
// first kLongestHeader bytes hold no newline.
size_t HeaderLength(const std::string& path, std::string* header) {
  std::ifstream in(path, std::ios::binary);
  char buffer[kLongestHeader] = {};
  in.read(buffer, sizeof buffer);
  const std::string head(buffer, static_cast<size_t>(in.gcount()));
  const size_t newline = head.find('\n');
  if (newline == std::string::npos) return 0;
  *header = head.substr(0, newline);
  return newline + 1;
}

Status CheckFrameFile(const std::string& path, char type) {
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || !std::filesystem::is_regular_file(path, ec))
    return Status::NotFound(path + ": listed in INDEX.txt but missing");
  if (type != 'd' && type != 'r') return Status::Ok();
  std::string header;
  const size_t header_length = HeaderLength(path, &header);
  if (header_length == 0) return Status::Corruption(path + ": no one-line PGM/PPM header");
  const size_t wanted = header_length + (type == 'd' ? kDepthBytes : kColourBytes);
  if (type == 'd' && header.rfind("P5 ", 0) != 0) return Status::Corruption(path + ": depth frame without a P5 header");
  if (size < wanted) {
    return Status::Corruption(path + ": " + std::to_string(size) + " bytes, a 640x480 frame needs " +
                              std::to_string(wanted));
  }
  return Status::Ok();
}

// fakenect parses a line with "%c-%lf-%u-%*s": type, time and timestamp.
bool ParseLine(const std::string& line, char* type) {
  char t = 0;
  double time = 0;
  unsigned stamp = 0;
  if (std::sscanf(line.c_str(), "%c-%lf-%u", &t, &time, &stamp) != 3) return false;
  *type = t;
  return std::isfinite(time);
}

}  // namespace

FakenectDumpWriter::FakenectDumpWriter(std::string dir, const DumpOptions& options)
    : dir_(std::move(dir)), options_(options), lookup_(MakeRawToMmTable(options.parameters)) {}

Result<FakenectDumpWriter> FakenectDumpWriter::Create(const std::string& dir, const DumpOptions& options) {
  if (!(options.fps > 0)) return Status::InvalidArgument("fakenect dump: fps must be > 0");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::IOError(dir + ": cannot create folder: " + ec.message());
  // An older dump's index goes first: until Finish(), the folder is no complete dump.
  std::filesystem::remove(dir + "/INDEX.txt", ec);
  if (ec) return Status::IOError(dir + "/INDEX.txt: cannot remove the old index: " + ec.message());
  return FakenectDumpWriter(dir, options);
}

std::string FakenectDumpWriter::FrameName(uint64_t k) const {
  const double time = options_.start_time_s + static_cast<double>(k) / options_.fps;
  const double ticks = std::round(static_cast<double>(k) * static_cast<double>(kTimestampHz) / options_.fps);
  const auto stamp = static_cast<uint32_t>(options_.start_timestamp + static_cast<uint64_t>(ticks));
  char name[96];
  std::snprintf(name, sizeof name, "d-%.6f-%" PRIu32 ".pgm", time, stamp);
  return name;
}

Status FakenectDumpWriter::Add(const DepthFrame& frame) {
  if (frame.width != kWidth || frame.height != kHeight) {
    return Status::InvalidArgument("fakenect dump: frames must be 640x480, not " + std::to_string(frame.width) + "x" +
                                   std::to_string(frame.height));
  }
  const std::string name = FrameName(names_.size());
  DEPTHCAP_RETURN_IF_ERROR(WriteFrameFile(dir_ + "/" + name, DepthFileBytes(frame, lookup_)));
  names_.push_back(name);
  return Status::Ok();
}

Status FakenectDumpWriter::Finish() {
  std::string index;
  for (const std::string& name : names_) index += name + "\n";
  return WriteFileAtomically(dir_ + "/INDEX.txt", std::vector<uint8_t>(index.begin(), index.end()));
}

Result<DumpSummary> CheckFakenectDump(const std::string& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return Status::NotFound(dir + ": no such fakenect dump folder");
  const std::string index_path = dir + "/INDEX.txt";
  std::ifstream index(index_path);
  if (!index) return Status::NotFound(index_path + ": missing (not a fakenect dump)");
  DumpSummary summary;
  std::string line;
  while (std::getline(index, line)) {
    if (line.empty()) break;  // fakenect's end of the dump
    char type = 0;
    if (!ParseLine(line, &type)) {
      return Status::Corruption(index_path + ": line " + std::to_string(summary.lines + 1) + " '" + line +
                                "' is not TYPE-TIME-TIMESTAMP");
    }
    DEPTHCAP_RETURN_IF_ERROR(CheckFrameFile(dir + "/" + line, type));
    ++summary.lines;
    if (type == 'd') ++summary.depth_frames;
  }
  return summary;
}

Result<std::vector<uint16_t>> ReadFakenectDepth(const std::string& path) {
  DEPTHCAP_RETURN_IF_ERROR(CheckFrameFile(path, 'd'));
  std::string header;
  const size_t skip = HeaderLength(path, &header);
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(skip));
  std::vector<uint8_t> bytes(kDepthBytes);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<size_t>(in.gcount()) != bytes.size()) return Status::IOError(path + ": short read");
  std::vector<uint16_t> raw(bytes.size() / 2);
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = static_cast<uint16_t>(bytes[2 * i] | (bytes[2 * i + 1] << 8));
  return raw;
}

}  // namespace depthcap::kinect
