depthcap_library(depthcap_image
  SOURCES rgb_image.cc png.cc
  DEPS depthcap_core ZLIB::ZLIB)
