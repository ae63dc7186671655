# The executables: depthcap (the CLI). May include lib/ and platform/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/depthcap/CMakeLists.txt)
  add_subdirectory(depthcap)
endif()
