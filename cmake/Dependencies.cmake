# Finds the Debian packages listed in tools/deps and wraps each as an imported target
# (dep::opencv, dep::matio, ...). Debian's small OpenCV packages ship no CMake config,
# oscpack none either, so those are found by header and library name.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)

function(depthcap_find_library target header header_suffix)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  string(MAKE_C_IDENTIFIER "${target}" var)
  find_path(${var}_INCLUDE ${header} PATH_SUFFIXES ${header_suffix} REQUIRED)
  set(libs "")
  foreach(lib IN LISTS ARG_LIBS)
    find_library(${var}_${lib}_LIB NAMES ${lib} REQUIRED)
    list(APPEND libs ${${var}_${lib}_LIB})
  endforeach()
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  target_include_directories(${target} SYSTEM INTERFACE ${${var}_INCLUDE})
  target_link_libraries(${target} INTERFACE ${libs})
endfunction()

depthcap_find_library(dep::opencv opencv2/core.hpp opencv4
  LIBS opencv_imgproc opencv_flann opencv_core)
# libmatio's arm64 -dev package cannot sit beside the amd64 one (libhdf5-dev clashes);
# its headers are architecture-independent, so a cross build takes the runtime
# library by its soname.
find_path(MATIO_INCLUDE matio.h REQUIRED)
find_library(MATIO_LIB NAMES matio libmatio.so.11 REQUIRED)
add_library(dep::matio INTERFACE IMPORTED GLOBAL)
target_include_directories(dep::matio SYSTEM INTERFACE ${MATIO_INCLUDE})
target_link_libraries(dep::matio INTERFACE ${MATIO_LIB})
depthcap_find_library(dep::sqlite sqlite3.h "" LIBS sqlite3)
depthcap_find_library(dep::openni2 OpenNI.h openni2 LIBS OpenNI2)
depthcap_find_library(dep::oscpack osc/OscOutboundPacketStream.h oscpack LIBS oscpack)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_path(TOMLPP_INCLUDE toml++/toml.h REQUIRED)

if(DEPTHCAP_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
endif()
if(DEPTHCAP_BENCHMARKS)
  find_package(benchmark QUIET)
  if(NOT benchmark_FOUND)
    message(STATUS "Google Benchmark not found: benchmarks are not built")
    set(DEPTHCAP_BENCHMARKS OFF)
  endif()
endif()
