# The daemon's configuration: TOML (toml++, header-only) with line-numbered
# diagnostics, and command-line overrides. systemd/depthcap.toml, the commented
# example, is embedded as a raw string (generated header) so it has one source.
set(DEPTHCAP_EXAMPLE_CONFIG ${PROJECT_SOURCE_DIR}/systemd/depthcap.toml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEPTHCAP_EXAMPLE_CONFIG})
file(READ ${DEPTHCAP_EXAMPLE_CONFIG} DEPTHCAP_EXAMPLE_CONFIG_TEXT)
configure_file(example_config.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/lib/config/example_config.h @ONLY)

depthcap_library(depthcap_config
  SOURCES daemon_config.h config_keys.cc did_you_mean.cc text_limits.cc parse.cc override.cc format.cc example.cc
  DEPS depthcap_core depthcap_io)
target_include_directories(depthcap_config PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(depthcap_config SYSTEM PRIVATE ${TOMLPP_INCLUDE})
