depthcap_library(depthcap_io
  SOURCES file_bytes.cc raw_u16.cc mat_structure.cc mat_matrix.cc mat_inflate.cc msr_depth.cc
          msr_skeleton.cc msr_dataset.cc recording.cc
  DEPS depthcap_core dep::matio ZLIB::ZLIB)
