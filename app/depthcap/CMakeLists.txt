# depthcap: the CLI. Every cmd_*.cc registers one command (see command.h).
file(GLOB DEPTHCAP_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_subdirectory(eval)
add_executable(depthcap main.cc command.cc args.cc bench_dtw.cc enroll_items.cc msr_frames.cc synthetic_frames.cc
               ${DEPTHCAP_COMMANDS})
depthcap_target_defaults(depthcap)
target_compile_definitions(depthcap PRIVATE DEPTHCAP_VERSION="${PROJECT_VERSION}")
# Every library target of lib/ and platform/ (depthcap_library records them).
get_property(DEPTHCAP_LIBS GLOBAL PROPERTY DEPTHCAP_LIBRARIES)
target_link_libraries(depthcap PRIVATE depthcap_eval ${DEPTHCAP_LIBS} dep::opencv)
# In the build tree the CLI finds the private OpenNI2 folder (our driver + the .oni
# player) through its run path, so no LD_LIBRARY_PATH is needed; installed, it uses
# the system's OpenNI2 and drivers folder (docs/virtual-camera.md).
if(DEPTHCAP_OPENNI2_DIR)
  set_target_properties(depthcap PROPERTIES BUILD_RPATH ${DEPTHCAP_OPENNI2_DIR})
  add_dependencies(depthcap depthcap_openni2_dir)
endif()
install(TARGETS depthcap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT depthcap)
