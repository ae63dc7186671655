# The pipeline, one target per stage of the data path:
#   core -> io (recordings) -> segment -> contour -> descriptor ; segment -> skeleton
# lib/ is pure: no OpenNI2, no sockets, no systemd (those live in platform/).
depthcap_library(depthcap_core
  SOURCES core/status.cc core/depth_frame.cc core/mask.cc core/skeleton.cc)

depthcap_add_module_folders()
