# The executables: depthcap (the CLI) and depthcapd (the daemon). May include lib/ and platform/.
foreach(exe depthcap depthcapd)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${exe}/CMakeLists.txt)
    add_subdirectory(${exe})
  endif()
endforeach()
