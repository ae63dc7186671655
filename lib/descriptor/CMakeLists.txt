# The fixed-point Fourier descriptor (paper eqs. 2-4), and the descriptors of the
# person's side and top projections.
depthcap_library(depthcap_descriptor
  SOURCES fourier.cc descriptor.cc projection.cc
  DEPS depthcap_core depthcap_fixed depthcap_contour)

# The double-precision reference, linked by tests only.
depthcap_library(depthcap_descriptor_reference
  SOURCES reference.cc
  DEPS depthcap_descriptor)
