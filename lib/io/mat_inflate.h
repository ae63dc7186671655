// Inside lib/io: a compressed MATLAB v5 element (miCOMPRESSED) inflated as a byte
// stream through zlib, in fixed-size pieces (an 8 MB depth sequence is never held
// whole), so that its content can be checked before libmatio reads it.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>

#include "lib/core/status.h"
#include "lib/io/mat_matrix.h"

namespace depthcap::mat_internal {

// Inflates the zlib stream in `data` (the element's declared bytes). Read and Skip
// fail when the stream ends first or zlib finds an error (then failure() says which).
// REQUIRES: `data` outlives the stream.
class InflateStream : public ByteStream {
 public:
  InflateStream(const uint8_t* data, size_t size);
  ~InflateStream() override;
  InflateStream(const InflateStream&) = delete;
  InflateStream& operator=(const InflateStream&) = delete;

  bool Read(uint8_t* out, size_t n) override;
  bool Skip(uint64_t n) override;

  // Bytes handed out (read or skipped) so far.
  uint64_t position() const { return position_; }

  // Inflates what is left to the stream's end: OK when zlib reaches the end of the
  // stream (its adler32 check passed), no inflated byte is left over (`what` names the
  // content, for the message) and no compressed byte follows the stream.
  Status Finish(const std::string& where, const std::string& what);

  // Why a Read or Skip failed: zlib's error, or that the stream ended; "" if none did.
  std::string failure() const;

 private:
  // Makes at least one inflated byte available; false at the stream's end or on error.
  bool Fill();
  // Notes that a Read or Skip wanted more than the stream held; returns false.
  bool RanOut();

  z_stream z_{};
  bool initialised_ = false;
  bool ended_ = false;    // zlib reached the end of the stream
  bool ran_out_ = false;  // a Read or Skip found the stream ended
  std::string error_;     // zlib's complaint, or that the stream was cut
  uint8_t buffer_[1 << 16];
  size_t begin_ = 0, end_ = 0;  // unread inflated bytes: buffer_[begin_, end_)
  uint64_t position_ = 0;
  size_t input_size_;
};

}  // namespace depthcap::mat_internal
