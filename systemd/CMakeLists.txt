# The service files and where `cmake --install` puts them:
#   depthcapd.service   the unit, generated from depthcapd.service.in with ExecStart=
#                       and --config from the install prefix -> DEPTHCAP_SYSTEMD_UNIT_DIR
#   depthcap.sysusers   the depthcap user and group -> <prefix>/lib/sysusers.d/depthcap.conf
#   depthcap.toml       the example configuration, every key at its default, as the
#                       configuration itself -> DEPTHCAP_CONFIG_DIR (/etc/depthcap)
#   99-depthcap-cameras.rules  only with DEPTHCAP_INSTALL_UDEV_RULE=ON: systems whose
#                       OpenNI2/libfreenect do not make the camera nodes accessible
#                       (docs/service.md, appendix); Debian's libopenni2-0 does.
# Everything but the udev rule is component "depthcap" (the depthcap package).
include(GNUInstallDirs)

# bookworm keeps units in /lib/systemd/system (systemd.pc says so); elsewhere units
# go below the prefix, which systemd also reads for /usr/local.
set(default_unit_dir "${CMAKE_INSTALL_PREFIX}/lib/systemd/system")
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  pkg_get_variable(systemd_pc_unit_dir systemd systemdsystemunitdir)
  if(systemd_pc_unit_dir)
    set(default_unit_dir "${systemd_pc_unit_dir}")
  endif()
endif()
set(DEPTHCAP_SYSTEMD_UNIT_DIR "${default_unit_dir}" CACHE PATH "where depthcapd.service is installed")
option(DEPTHCAP_INSTALL_UDEV_RULE "install 99-depthcap-cameras.rules (not needed with Debian's libopenni2-0)" OFF)
set(DEPTHCAP_UDEV_RULES_DIR "/etc/udev/rules.d" CACHE PATH "where the udev rule is installed, when it is")

# The configuration stays in /etc/depthcap whatever the prefix: depthcapd's default
# --config and the unit's ConfigurationDirectory= name it.
set(DEPTHCAP_CONFIG_DIR "/etc/depthcap" CACHE PATH "where depthcap.toml is installed")
set(DEPTHCAP_CONFIG_FILE "${DEPTHCAP_CONFIG_DIR}/depthcap.toml")
configure_file(depthcapd.service.in ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service @ONLY)
set(DEPTHCAP_UNIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service CACHE INTERNAL "the generated unit")

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service DESTINATION ${DEPTHCAP_SYSTEMD_UNIT_DIR}
        COMPONENT depthcap)
install(FILES depthcap.sysusers DESTINATION lib/sysusers.d RENAME depthcap.conf
        COMPONENT depthcap)
install(FILES depthcap.toml DESTINATION ${DEPTHCAP_CONFIG_DIR} COMPONENT depthcap)
if(DEPTHCAP_INSTALL_UDEV_RULE)
  install(FILES 99-depthcap-cameras.rules DESTINATION ${DEPTHCAP_UDEV_RULES_DIR} COMPONENT udev)
endif()
