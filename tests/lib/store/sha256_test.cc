#include <catch2/catch.hpp>

#include <string>

#include "lib/store/sha256.h"

namespace depthcap {
namespace {

std::string Hash(const std::string& text) {
  Sha256 h;
  h.Update(text);
  return h.FinishHex();
}

TEST_CASE("SHA-256 matches the FIPS 180-4 examples", "[store][sha256]") {
  CHECK(Hash("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(Hash("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(Hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(Hash(std::string(1000000, 'a')) == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("SHA-256 gives the same digest however the input is split", "[store][sha256]") {
  const std::string text(200, 'x');
  Sha256 h;
  for (size_t i = 0; i < text.size(); i += 7) h.Update(text.substr(i, 7));
  CHECK(h.FinishHex() == Hash(text));
}

}  // namespace
}  // namespace depthcap
