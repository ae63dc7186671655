# depthcap: the CLI. Every cmd_*.cc registers one command (see command.h).
file(GLOB DEPTHCAP_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(depthcap main.cc args.cc eval_features.cc ${DEPTHCAP_COMMANDS})
depthcap_target_defaults(depthcap)
# Every library target of lib/ and platform/ (depthcap_library records them).
get_property(DEPTHCAP_LIBS GLOBAL PROPERTY DEPTHCAP_LIBRARIES)
target_link_libraries(depthcap PRIVATE ${DEPTHCAP_LIBS})
