depthcap_library(depthcap_term SOURCES progress.cc)
