# depthcapd: the mailbox, capture thread, service loop, options, USB hot-plug and the
# database loader (unit tests with fake cameras, real SQLite files), then end to end
# (daemon_e2e_*, below).
depthcap_test(daemon_test
  SOURCES fake_source.cc mailbox_test.cc capture_test.cc service_test.cc options_test.cc hotplug_test.cc
          model_loader_test.cc send_errors_test.cc target_keys_test.cc
  DEPS depthcapd_core depthcap_enroll depthcap_test_io dep::sqlite)

# End to end: depthcapd on the virtual camera and .oni recordings of it, to oscdump and
# python-osc on 127.0.0.1, with SIGHUP/SIGTERM and a NOTIFY_SOCKET of the test's own.
# One at a time (OpenNI2, see cmake/Targets.cmake); 77 = skipped, with the reason.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(e2e_env "DEPTHCAPD=$<TARGET_FILE:depthcapd>;DEPTHCAP=$<TARGET_FILE:depthcap>;DEPTHCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(e2e_env "${e2e_env};DEPTHCAP_UNDER_EMULATOR=1")
  endif()
  foreach(case help check_config config config_reload oscdump python_osc replay reload identity notify camera_later
               camera_loss leave target_options)
    add_test(NAME daemon_e2e_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.py ${case})
    set_tests_properties(daemon_e2e_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE
      ENVIRONMENT "${e2e_env}")
  endforeach()
endif()
