depthcap_test(systemd_test SOURCES notify_test.cc log_test.cc signals_test.cc DEPS depthcap_systemd)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  # The thread test is skipped there (log_test.cc says why).
  target_compile_definitions(systemd_test PRIVATE DEPTHCAP_TESTS_RUN_UNDER_EMULATOR=1)
endif()
