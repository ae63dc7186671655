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
# Empty (the default): derived from the prefix at each configure.
set(DEPTHCAP_SYSTEMD_UNIT_DIR "" CACHE PATH "where depthcapd.service is installed (empty: from the prefix)")
set(unit_dir "${DEPTHCAP_SYSTEMD_UNIT_DIR}")
if(NOT unit_dir AND CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  pkg_get_variable(unit_dir systemd systemdsystemunitdir)
endif()
if(NOT unit_dir)
  set(unit_dir "${CMAKE_INSTALL_PREFIX}/lib/systemd/system")
endif()
option(DEPTHCAP_INSTALL_UDEV_RULE "install 99-depthcap-cameras.rules (not needed with Debian's libopenni2-0)" OFF)
set(DEPTHCAP_UDEV_RULES_DIR "/etc/udev/rules.d" CACHE PATH "where the udev rule is installed, when it is")

# The configuration stays in /etc/depthcap whatever the prefix: depthcapd's default
# --config and the unit's ConfigurationDirectory= name it.
set(DEPTHCAP_CONFIG_DIR "/etc/depthcap" CACHE PATH "where depthcap.toml is installed")
set(DEPTHCAP_CONFIG_FILE "${DEPTHCAP_CONFIG_DIR}/depthcap.toml")
configure_file(depthcapd.service.in ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service @ONLY)
set(DEPTHCAP_UNIT_FILE ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service CACHE INTERNAL "the generated unit")

install(FILES ${CMAKE_CURRENT_BINARY_DIR}/depthcapd.service DESTINATION ${unit_dir}
        COMPONENT depthcap)
install(FILES depthcap.sysusers DESTINATION lib/sysusers.d RENAME depthcap.conf
        COMPONENT depthcap)
install(FILES depthcap.toml DESTINATION ${DEPTHCAP_CONFIG_DIR} COMPONENT depthcap)
if(DEPTHCAP_INSTALL_UDEV_RULE)
  install(FILES 99-depthcap-cameras.rules DESTINATION ${DEPTHCAP_UDEV_RULES_DIR} COMPONENT udev)
endif()
