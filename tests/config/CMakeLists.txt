depthcap_test(config_test SOURCES config_test.cc override_test.cc limits_test.cc DEPS depthcap_config)
# The example config is read from the source tree.
target_compile_definitions(config_test PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# depthcapd with hostile config files (--check-config, start-up, SIGHUP) and --set on
# a --target, end to end; the helpers of tests/daemon/e2e_test.py, one at a time.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(config_e2e_env "DEPTHCAPD=$<TARGET_FILE:depthcapd>;DEPTHCAP=$<TARGET_FILE:depthcap>;DEPTHCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(config_e2e_env "${config_e2e_env};DEPTHCAP_UNDER_EMULATOR=1")
  endif()
  foreach(case check_config reload target_set)
    add_test(NAME config_e2e_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/config_e2e_test.py ${case})
    set_tests_properties(config_e2e_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK openni2
      ENVIRONMENT "${config_e2e_env}")
  endforeach()
endif()

# tools/soak for 24 s: SIGHUPs with good and bad databases and configs (the deep
# TOML among them), a receiver coming and going; its PASS/FAIL verdict. Native only.
if(Python3_Interpreter_FOUND AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME soak_short
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/soak --build ${PROJECT_BINARY_DIR}
                   --minutes 0.4 --step 3)
  set_tests_properties(soak_short PROPERTIES TIMEOUT 300 RESOURCE_LOCK openni2)
endif()
