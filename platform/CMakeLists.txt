# Everything OS or device: terminal, files written atomically, and (later) OpenNI2,
# the virtual-camera driver, UDP, signals and systemd. May include lib/, never app/.
foreach(module fs term)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
