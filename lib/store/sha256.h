// SHA-256 (FIPS 180-4), written for depthcap: the motions' content hashes and the
// database identity. Checked against the FIPS 180-4 example vectors in tests/lib/store.
//
// Thread-safety: a Sha256 object is used by one thread at a time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace depthcap {

class Sha256 {
 public:
  Sha256();
  void Update(const void* data, size_t size);
  void Update(const std::string& text) { Update(text.data(), text.size()); }
  // The 32-byte digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Finish();
  // Finish() as 64 lower-case hex digits.
  std::string FinishHex();

 private:
  void Compress(const uint8_t* block);
  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> block_{};
  size_t block_used_ = 0;
  uint64_t total_bytes_ = 0;
};

// Lower-case hex of `size` bytes.
std::string ToHex(const uint8_t* bytes, size_t size);

}  // namespace depthcap
