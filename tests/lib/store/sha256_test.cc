#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "lib/store/sha256.h"

namespace depthcap {
namespace {

std::string Hash(const std::string& text, Sha256Code code = Sha256Code::kBest) {
  Sha256 h(code);
  h.Update(text);
  return h.FinishHex();
}

TEST_CASE("SHA-256 matches the FIPS 180-4 examples", "[store][sha256]") {
  // Both implementations (the same one twice on a CPU without the SHA extensions).
  for (Sha256Code code : {Sha256Code::kPortable, Sha256Code::kBest}) {
    INFO((code == Sha256Code::kBest ? "best, hardware: " : "portable, hardware: ") << Sha256HasHardware());
    CHECK(Hash("", code) == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    CHECK(Hash("abc", code) == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(Hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq", code) ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(Hash(std::string(1000000, 'a'), code) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  }
}

TEST_CASE("SHA-256's two implementations agree on every length to 3 blocks", "[store][sha256]") {
  std::string text(200, '\0');
  uint32_t x = 12345;
  for (char& c : text) {
    x = x * 1103515245u + 12345u;
    c = static_cast<char>(x >> 24);
  }
  for (size_t n = 0; n <= text.size(); ++n) {
    INFO(n << " bytes");
    REQUIRE(Hash(text.substr(0, n), Sha256Code::kBest) == Hash(text.substr(0, n), Sha256Code::kPortable));
  }
}

TEST_CASE("SHA-256 gives the same digest however the input is split", "[store][sha256]") {
  // 1000 bytes that differ from their neighbours, so a byte out of place shows; the
  // digest is Python's hashlib.sha256(bytes((i * 31 + 7) % 256 for i in range(1000))).
  std::string text(1000, '\0');
  for (size_t i = 0; i < text.size(); ++i) text[i] = static_cast<char>((i * 31 + 7) % 256);
  const std::string digest = "5097e7d587352f5097062ae679f37bda5802d9f875aba14c8cb4d1a188ada179";
  CHECK(Hash(text) == digest);
  for (size_t piece : {1, 7, 63, 64, 65, 130, 999}) {
    INFO("pieces of " << piece << " bytes");
    Sha256 h;
    for (size_t i = 0; i < text.size(); i += piece) h.Update(text.substr(i, piece));
    CHECK(h.FinishHex() == digest);
  }
}

}  // namespace
}  // namespace depthcap
