#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>

#include "lib/io/file_bytes.h"
#include "platform/fs/atomic_file.h"

using namespace depthcap;
namespace fs = std::filesystem;

TEST_CASE("Atomic writes replace whole files and leave nothing on failure", "[platform]") {
  const fs::path dir = fs::temp_directory_path() / ("depthcap-atomic-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.bin").string();
  REQUIRE(WriteFileAtomically(path, {1, 2, 3}).ok());
  REQUIRE(WriteFileAtomically(path, {4, 5}).ok());
  CHECK(*ReadFileBytes(path) == std::vector<uint8_t>{4, 5});
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);

  const Status missing = WriteFileAtomically((dir / "no" / "x.bin").string(), {1});
  CHECK(missing.code() == StatusCode::kIOError);
  CHECK(missing.message().find("x.bin") != std::string::npos);
  fs::remove_all(dir);
}
