# depthcap: the CLI. Every cmd_*.cc registers one command (see command.h).
file(GLOB DEPTHCAP_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(depthcap main.cc args.cc ${DEPTHCAP_COMMANDS})
depthcap_target_defaults(depthcap)
set(DEPTHCAP_APP_DEPS depthcap_core)
foreach(t depthcap_io depthcap_synth depthcap_performer depthcap_segment depthcap_contour depthcap_descriptor
          depthcap_skeleton depthcap_image depthcap_eval depthcap_term depthcap_fs)
  if(TARGET ${t})
    list(APPEND DEPTHCAP_APP_DEPS ${t})
  endif()
endforeach()
target_link_libraries(depthcap PRIVATE ${DEPTHCAP_APP_DEPS})
