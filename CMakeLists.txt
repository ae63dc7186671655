# depthcap — depth-camera motion capture for single-board computers.
# The build mirrors the data path: each lib/ module is its own target with explicit
# links, so an include against the folder rules (see README.md) fails to build.
cmake_minimum_required(VERSION 3.18)
project(depthcap VERSION 0.1.0 LANGUAGES C CXX)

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

include(cmake/Dependencies.cmake)
include(cmake/Targets.cmake)
if(DEPTHCAP_FUZZ)
  include(fuzz/sanitizers.cmake)
endif()

add_subdirectory(lib)
add_subdirectory(platform)
add_subdirectory(app)
if(DEPTHCAP_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DEPTHCAP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEPTHCAP_FUZZ)
  add_subdirectory(fuzz)
endif()
