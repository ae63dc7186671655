#include <catch2/catch.hpp>

#include <sys/stat.h>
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

TEST_CASE("A pending file replaces its path only when committed", "[platform]") {
  const fs::path dir = fs::temp_directory_path() / ("depthcap-pending-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "out.oni").string();
  REQUIRE(WriteFileAtomically(path, {1, 2, 3}).ok());
  std::string temp;
  {
    Result<PendingFile> pending = PendingFile::Begin(path, ".oni");
    REQUIRE(pending.ok());
    temp = pending->temp_path();
    CHECK(temp.ends_with(".oni"));
    CHECK(fs::path(temp).parent_path() == dir);
    REQUIRE(WriteFileAtomically(temp, {9}).ok());  // stands for a writer that takes a path
  }                                                // not committed
  CHECK_FALSE(fs::exists(temp));
  CHECK(*ReadFileBytes(path) == std::vector<uint8_t>{1, 2, 3});
  {
    Result<PendingFile> pending = PendingFile::Begin(path, ".oni");
    REQUIRE(pending.ok());
    REQUIRE(WriteFileAtomically(pending->temp_path(), {7, 7}).ok());
    REQUIRE(pending->Commit().ok());
  }
  CHECK(*ReadFileBytes(path) == std::vector<uint8_t>{7, 7});
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);

  Result<PendingFile> nothing = PendingFile::Begin(path);
  REQUIRE(nothing.ok());
  CHECK(nothing->Commit().code() == StatusCode::kIOError);  // nothing was written
  CHECK(*ReadFileBytes(path) == std::vector<uint8_t>{7, 7});
  fs::remove_all(dir);
}

TEST_CASE("A directory at the path is refused and left alone", "[platform]") {
  const fs::path dir = fs::temp_directory_path() / ("depthcap-pending-dir-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out.bin");
  const std::string path = (dir / "out.bin").string();
  const Status refused = WriteFileAtomically(path, {1});
  CHECK(refused.code() == StatusCode::kInvalidArgument);
  CHECK_THAT(refused.message(), Catch::Contains(path) && Catch::Contains("is a directory"));
  CHECK(PendingFile::Begin(path).status().code() == StatusCode::kInvalidArgument);
  CHECK(fs::is_directory(path));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

TEST_CASE("A FIFO at the path is refused and kept, and a symbolic link keeps pointing", "[platform]") {
  const fs::path dir = fs::temp_directory_path() / ("depthcap-special-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string fifo = (dir / "pipe").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const Status refused = WriteFileAtomically(fifo, {1, 2});
  CHECK(refused.code() == StatusCode::kInvalidArgument);
  CHECK_THAT(refused.message(), Catch::Contains(fifo) && Catch::Contains("a FIFO"));
  CHECK(fs::is_fifo(fs::symlink_status(fifo)));

  fs::create_directories(dir / "real");
  const fs::path target = dir / "real" / "motions.txt";
  REQUIRE(WriteFileAtomically(target.string(), {1}).ok());
  const fs::path link = dir / "current.txt";
  fs::create_symlink(target, link);
  REQUIRE(WriteFileAtomically(link.string(), {5, 6}).ok());
  CHECK(fs::is_symlink(fs::symlink_status(link)));
  CHECK(*ReadFileBytes(target.string()) == std::vector<uint8_t>{5, 6});
  CHECK(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator()) == 1);

  const fs::path dangling = dir / "new.txt";
  fs::create_symlink(dir / "real" / "later.txt", dangling);
  REQUIRE(WriteFileAtomically(dangling.string(), {7}).ok());
  CHECK(fs::is_symlink(fs::symlink_status(dangling)));
  CHECK(*ReadFileBytes((dir / "real" / "later.txt").string()) == std::vector<uint8_t>{7});
  fs::remove_all(dir);
}
