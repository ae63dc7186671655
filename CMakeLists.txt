# depthcap — depth-camera motion capture for single-board computers.
# The build mirrors the data path: each lib/ module is its own target with explicit
# links, so an include against the folder rules (see README.md) fails to build.
cmake_minimum_required(VERSION 3.18)
project(depthcap VERSION 0.2.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(DEPTHCAP_WERROR "Treat warnings as errors" OFF)
option(DEPTHCAP_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DEPTHCAP_TESTS "Build the tests" ON)
option(DEPTHCAP_FUZZ "Build the libFuzzer targets of fuzz/ (clang; tools/fuzz)" OFF)
option(DEPTHCAP_QEMU_COUNTER "In an arm64 cross build, build the host's QEMU instruction counter" ON)

# Install locations (bin, lib/<triplet>, etc, share/doc) follow the GNU conventions;
# `cmake --install` installs every file the packages ship (debian/, docs/service.md).
include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Targets.cmake)
if(DEPTHCAP_FUZZ)
  include(fuzz/sanitizers.cmake)
endif()

add_subdirectory(lib)
add_subdirectory(platform)
add_subdirectory(app)
add_subdirectory(systemd)

# The technician's scripts beside the executables, and the documentation they need.
install(PROGRAMS tools/depthcap-sync tools/depthcap-watch DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT depthcap)
install(FILES README.md docs/service.md docs/daemon.md docs/database.md docs/osc.md docs/kinect-v1.md
              docs/virtual-camera.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT depthcap)
install(FILES docs/man/depthcap.1 docs/man/depthcap-sync.1 docs/man/depthcap-watch.1
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT depthcap)
install(FILES docs/man/depthcapd.8 DESTINATION ${CMAKE_INSTALL_MANDIR}/man8 COMPONENT depthcap)
if(DEPTHCAP_BENCHMARKS)
  add_subdirectory(bench)
endif()
# An arm64 cross build counts its programs' instructions under qemu-aarch64 with a
# plugin built for the host (tools/frame-cost --arm64).
if(DEPTHCAP_QEMU_COUNTER AND CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64")
  add_subdirectory(bench/qemu)
endif()
if(DEPTHCAP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEPTHCAP_FUZZ)
  add_subdirectory(fuzz)
endif()
