// SHA-256 (FIPS 180-4), written for depthcap: the motions' content hashes and the
// database identity. Checked against the FIPS 180-4 example vectors in tests/lib/store.
//
// Two implementations of the compression function, giving the same digests: portable
// C++ (about 3,000 instructions per 64-byte block), and on x86-64 CPUs with the SHA
// extensions (Intel SHA-NI: AMD Zen, Intel since Goldmont/Ice Lake; detected at run
// time with CPUID) those instructions (about 200 per block). The Raspberry Pi 4's
// Cortex-A72 has no SHA instructions usable here: it runs the portable code.
//
// Thread-safety: a Sha256 object is used by one thread at a time.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace depthcap {

enum class Sha256Code {
  kBest,      // the SHA extensions when this CPU has them, else portable
  kPortable,  // always the portable code (tests and benchmarks compare the two)
};

// Whether kBest means the SHA extensions on this CPU.
bool Sha256HasHardware();

class Sha256 {
 public:
  explicit Sha256(Sha256Code code = Sha256Code::kBest);
  void Update(const void* data, size_t size);
  void Update(const std::string& text) { Update(text.data(), text.size()); }
  // The 32-byte digest; the object must not be updated afterwards.
  std::array<uint8_t, 32> Finish();
  // Finish() as 64 lower-case hex digits.
  std::string FinishHex();

 private:
  // Compresses `blocks` consecutive 64-byte blocks into state_.
  void Compress(const uint8_t* data, size_t blocks);
  bool hardware_;
  std::array<uint32_t, 8> state_;
  std::array<uint8_t, 64> block_{};
  size_t block_used_ = 0;
  uint64_t total_bytes_ = 0;
};

// Lower-case hex of `size` bytes.
std::string ToHex(const uint8_t* bytes, size_t size);

}  // namespace depthcap
