# The unit file and sysusers file through systemd's own tools (77 = skipped when
# systemd is not installed). The unit test also proves it can fail, on broken copies.
add_test(NAME systemd_unit_verifies
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh unit ${DEPTHCAP_UNIT_FILE} /bin/true)
add_test(NAME systemd_sysusers_creates_the_user
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.sh sysusers ${PROJECT_SOURCE_DIR}/systemd/depthcap.sysusers)
set_tests_properties(systemd_unit_verifies systemd_sysusers_creates_the_user PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 120)
