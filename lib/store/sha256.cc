#include "lib/store/sha256.h"

#include <algorithm>
#include <cstring>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#include <immintrin.h>
#define DEPTHCAP_SHA256_X86 1
#endif

namespace depthcap {
namespace {

constexpr std::array<uint32_t, 64> kRoundConstants = {
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2};

constexpr uint32_t RotateRight(uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

uint32_t LoadBigEndian(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

}  // namespace

Sha256::Sha256(Sha256Code code)
    : hardware_(code == Sha256Code::kBest && Sha256HasHardware()), state_{0x6a09e667, 0xbb67ae85, 0x3c6ef372,
                                                                          0xa54ff53a, 0x510e527f, 0x9b05688c,
                                                                          0x1f83d9ab, 0x5be0cd19} {}

namespace {

// One round of FIPS 180-4 6.2.2 step 3 on the working variables, named as the caller
// rotates them (so no round moves eight values): d and h are the ones it changes.
inline void Round(uint32_t a, uint32_t b, uint32_t c, uint32_t& d, uint32_t e, uint32_t f, uint32_t g, uint32_t& h,
                  uint32_t k_plus_w) {
  // Ch(e, f, g) = (e & f) ^ (~e & g) and Maj(a, b, c) = (a & b) ^ (a & c) ^ (b & c),
  // each in one operation fewer.
  const uint32_t t1 =
      h + (RotateRight(e, 6) ^ RotateRight(e, 11) ^ RotateRight(e, 25)) + (g ^ (e & (f ^ g))) + k_plus_w;
  const uint32_t t2 = (RotateRight(a, 2) ^ RotateRight(a, 13) ^ RotateRight(a, 22)) + ((a & b) ^ (c & (a ^ b)));
  d += t1;
  h = t1 + t2;
}

// The portable compression of one block.
void CompressPortable(std::array<uint32_t, 8>& state, const uint8_t* block) {
  std::array<uint32_t, 64> w;
  for (size_t i = 0; i < 16; ++i) w[i] = LoadBigEndian(block + 4 * i);
  for (size_t i = 16; i < 64; ++i) {
    const uint32_t s0 = RotateRight(w[i - 15], 7) ^ RotateRight(w[i - 15], 18) ^ (w[i - 15] >> 3);
    const uint32_t s1 = RotateRight(w[i - 2], 17) ^ RotateRight(w[i - 2], 19) ^ (w[i - 2] >> 10);
    w[i] = w[i - 16] + s0 + w[i - 7] + s1;
  }
  uint32_t a = state[0], b = state[1], c = state[2], d = state[3];
  uint32_t e = state[4], f = state[5], g = state[6], h = state[7];
  for (size_t i = 0; i < 64; i += 8) {
    Round(a, b, c, d, e, f, g, h, kRoundConstants[i] + w[i]);
    Round(h, a, b, c, d, e, f, g, kRoundConstants[i + 1] + w[i + 1]);
    Round(g, h, a, b, c, d, e, f, kRoundConstants[i + 2] + w[i + 2]);
    Round(f, g, h, a, b, c, d, e, kRoundConstants[i + 3] + w[i + 3]);
    Round(e, f, g, h, a, b, c, d, kRoundConstants[i + 4] + w[i + 4]);
    Round(d, e, f, g, h, a, b, c, kRoundConstants[i + 5] + w[i + 5]);
    Round(c, d, e, f, g, h, a, b, kRoundConstants[i + 6] + w[i + 6]);
    Round(b, c, d, e, f, g, h, a, kRoundConstants[i + 7] + w[i + 7]);
  }
  state[0] += a, state[1] += b, state[2] += c, state[3] += d;
  state[4] += e, state[5] += f, state[6] += g, state[7] += h;
}

#ifdef DEPTHCAP_SHA256_X86
// The compression of `blocks` blocks with the SHA extensions (the layout of the state
// in the two registers, ABEF and CDGH, is the instructions'). Rounds 4g..4g+3 use the
// message words W[4g..4g+3], msg[g % 4]; the later words are made from the earlier
// ones as the rounds go (sha256msg1 three groups ahead, sha256msg2 one group ahead).
__attribute__((target("sha,sse4.1"))) void CompressShaNi(std::array<uint32_t, 8>& state, const uint8_t* data,
                                                         size_t blocks) {
  const __m128i byte_swap = _mm_set_epi64x(0x0c0d0e0f08090a0bULL, 0x0405060700010203ULL);
  __m128i tmp = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&state[0])), 0xB1);     // CDAB
  __m128i state1 = _mm_shuffle_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(&state[4])), 0x1B);  // EFGH
  __m128i state0 = _mm_alignr_epi8(tmp, state1, 8);                                                        // ABEF
  state1 = _mm_blend_epi16(state1, tmp, 0xF0);                                                             // CDGH
  for (; blocks > 0; --blocks, data += 64) {
    const __m128i abef = state0, cdgh = state1;
    __m128i msg[4];
#pragma GCC unroll 16  // unrolled, msg[] stays in registers
    for (int g = 0; g < 16; ++g) {
      __m128i& w = msg[g % 4];
      if (g < 4) w = _mm_shuffle_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(data + 16 * g)), byte_swap);
      __m128i k_plus_w =
          _mm_add_epi32(w, _mm_loadu_si128(reinterpret_cast<const __m128i*>(kRoundConstants.data() + 4 * g)));
      state1 = _mm_sha256rnds2_epu32(state1, state0, k_plus_w);
      if (g >= 3 && g < 15) {  // W[4g+4..4g+7] from msg1's partial and the last two groups
        __m128i& next = msg[(g + 1) % 4];
        next = _mm_add_epi32(next, _mm_alignr_epi8(w, msg[(g + 3) % 4], 4));
        next = _mm_sha256msg2_epu32(next, w);
      }
      k_plus_w = _mm_shuffle_epi32(k_plus_w, 0x0E);
      state0 = _mm_sha256rnds2_epu32(state0, state1, k_plus_w);
      if (g >= 1 && g < 13) msg[(g + 3) % 4] = _mm_sha256msg1_epu32(msg[(g + 3) % 4], w);
    }
    state0 = _mm_add_epi32(state0, abef);
    state1 = _mm_add_epi32(state1, cdgh);
  }
  tmp = _mm_shuffle_epi32(state0, 0x1B);        // FEBA
  state1 = _mm_shuffle_epi32(state1, 0xB1);     // DCHG
  state0 = _mm_blend_epi16(tmp, state1, 0xF0);  // DCBA
  state1 = _mm_alignr_epi8(state1, tmp, 8);     // HGFE
  _mm_storeu_si128(reinterpret_cast<__m128i*>(&state[0]), state0);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(&state[4]), state1);
}

bool CpuHasShaNi() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid(1, &eax, &ebx, &ecx, &edx) == 0) return false;
  const bool ssse3_sse41 = (ecx & bit_SSSE3) != 0 && (ecx & bit_SSE4_1) != 0;
  if (__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx) == 0) return false;
  return ssse3_sse41 && (ebx & bit_SHA) != 0;
}
#endif

}  // namespace

bool Sha256HasHardware() {
#ifdef DEPTHCAP_SHA256_X86
  static const bool has = CpuHasShaNi();
  return has;
#else
  return false;
#endif
}

void Sha256::Compress(const uint8_t* data, size_t blocks) {
#ifdef DEPTHCAP_SHA256_X86
  if (hardware_) {
    CompressShaNi(state_, data, blocks);
    return;
  }
#endif
  for (size_t i = 0; i < blocks; ++i) CompressPortable(state_, data + 64 * i);
}

void Sha256::Update(const void* data, size_t size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  total_bytes_ += size;
  if (block_used_ > 0) {  // complete the buffered block first
    const size_t take = std::min(size, block_.size() - block_used_);
    std::memcpy(block_.data() + block_used_, bytes, take);
    block_used_ += take;
    bytes += take;
    size -= take;
    if (block_used_ < block_.size()) return;
    Compress(block_.data(), 1);
    block_used_ = 0;
  }
  const size_t blocks = size / block_.size();
  if (blocks > 0) Compress(bytes, blocks);
  bytes += blocks * block_.size();
  size -= blocks * block_.size();
  std::memcpy(block_.data(), bytes, size);
  block_used_ = size;
}

std::array<uint8_t, 32> Sha256::Finish() {
  const uint64_t bit_length = total_bytes_ * 8;
  const uint8_t one_bit = 0x80;
  Update(&one_bit, 1);
  const uint8_t zero = 0;
  while (block_used_ != 56) Update(&zero, 1);
  uint8_t length[8];
  for (int i = 0; i < 8; ++i) length[i] = static_cast<uint8_t>(bit_length >> (56 - 8 * i));
  Update(length, 8);
  std::array<uint8_t, 32> digest{};
  for (size_t i = 0; i < 8; ++i) {
    for (size_t b = 0; b < 4; ++b) digest[4 * i + b] = static_cast<uint8_t>(state_[i] >> (24 - 8 * b));
  }
  return digest;
}

std::string Sha256::FinishHex() {
  const std::array<uint8_t, 32> d = Finish();
  return ToHex(d.data(), d.size());
}

std::string ToHex(const uint8_t* bytes, size_t size) {
  static const char kDigits[] = "0123456789abcdef";
  std::string out;
  out.reserve(2 * size);
  for (size_t i = 0; i < size; ++i) {
    out.push_back(kDigits[bytes[i] >> 4]);
    out.push_back(kDigits[bytes[i] & 15]);
  }
  return out;
}

}  // namespace depthcap
