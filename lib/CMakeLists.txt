# The pipeline, one target per stage of the data path:
#   core -> io (recordings) -> segment -> contour -> descriptor ; segment -> skeleton
# lib/ is pure: no OpenNI2, no sockets, no systemd (those live in platform/).
depthcap_library(depthcap_core
  SOURCES core/status.cc core/depth_frame.cc core/mask.cc core/skeleton.cc)

foreach(module io synth performer segment contour descriptor skeleton image eval)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
