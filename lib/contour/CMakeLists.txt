# The person's outer boundary (OpenCV findContours) and integer arc-length resampling.
depthcap_library(depthcap_contour
  SOURCES contour.cc
  DEPS depthcap_core depthcap_fixed dep::opencv)
