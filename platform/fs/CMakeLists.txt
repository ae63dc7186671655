depthcap_library(depthcap_fs SOURCES atomic_file.cc DEPS depthcap_core)
