# Fixed-point arithmetic: Q formats, rounding, integer sqrt, table cos/sin.
depthcap_library(depthcap_fixed
  SOURCES fixed.cc trig.cc)
