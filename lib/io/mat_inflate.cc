#include "lib/io/mat_inflate.h"

#include <algorithm>
#include <cstring>

namespace depthcap::mat_internal {

InflateStream::InflateStream(const uint8_t* data, size_t size) : input_size_(size) {
  z_.next_in = const_cast<Bytef*>(data);  // zlib's API is not const; it does not write
  z_.avail_in = static_cast<uInt>(size);
  if (inflateInit(&z_) == Z_OK) {
    initialised_ = true;
  } else {
    error_ = "zlib could not start inflating";
  }
}

InflateStream::~InflateStream() {
  if (initialised_) inflateEnd(&z_);
}

bool InflateStream::Fill() {
  if (begin_ < end_) return true;
  if (!initialised_ || !error_.empty() || ended_) return false;
  begin_ = end_ = 0;
  while (end_ == 0) {
    z_.next_out = buffer_;
    z_.avail_out = sizeof buffer_;
    const int rc = inflate(&z_, Z_NO_FLUSH);
    end_ = sizeof buffer_ - z_.avail_out;
    if (rc == Z_STREAM_END) {
      ended_ = true;
      return end_ > 0;
    } else if (rc == Z_BUF_ERROR || (rc == Z_OK && end_ == 0 && z_.avail_in == 0)) {
      error_ = "the zlib stream is cut short (no end of stream in its " + std::to_string(input_size_) + " bytes)";
      return false;
    } else if (rc != Z_OK) {
      error_ = std::string("zlib: ") + (z_.msg != nullptr ? z_.msg : "inflate failed") + " (corrupted data)";
      return false;
    }
  }
  return true;
}

bool InflateStream::RanOut() {
  if (error_.empty()) ran_out_ = true;
  return false;
}

bool InflateStream::Read(uint8_t* out, size_t n) {
  while (n > 0) {
    if (!Fill()) return RanOut();
    const size_t take = std::min(n, end_ - begin_);
    std::memcpy(out, buffer_ + begin_, take);
    begin_ += take;
    position_ += take;
    out += take;
    n -= take;
  }
  return true;
}

bool InflateStream::Skip(uint64_t n) {
  while (n > 0) {
    if (!Fill()) return RanOut();
    const size_t take = static_cast<size_t>(std::min<uint64_t>(n, end_ - begin_));
    begin_ += take;
    position_ += take;
    n -= take;
  }
  return true;
}

std::string InflateStream::failure() const {
  if (!error_.empty()) return error_;
  return ran_out_ ? "its zlib stream ends before the data it declares" : "";
}

Status InflateStream::Finish(const std::string& where, const std::string& what) {
  const uint64_t declared = position_;
  uint64_t extra = 0;
  while (Fill()) {
    extra += end_ - begin_;
    begin_ = end_;
  }
  if (!ended_) return Status::Corruption(where + ": " + failure());
  if (extra > 0) {
    return Status::Corruption(where + ": inflates to " + std::to_string(declared + extra) + " bytes, but " + what +
                              " declares " + std::to_string(declared));
  }
  if (z_.avail_in != 0) {
    return Status::Corruption(where + ": " + std::to_string(z_.avail_in) + " bytes follow the end of its zlib stream");
  }
  return Status::Ok();
}

}  // namespace depthcap::mat_internal
