# depthcapd: the mailbox, capture thread, service loop, options, USB hot-plug and the
# database loader (unit tests with fake cameras, real SQLite files), then end to end
# (daemon_e2e_*, below).
depthcap_test(daemon_test
  SOURCES fake_source.cc mailbox_test.cc capture_test.cc service_test.cc options_test.cc hotplug_test.cc
          model_loader_test.cc send_errors_test.cc target_keys_test.cc
  DEPS depthcapd_core depthcap_enroll depthcap_test_io depthcap_test_pipeline dep::sqlite)

# End to end: depthcapd on the virtual camera and .oni recordings of it, to oscdump and
# python-osc on 127.0.0.1, with SIGHUP/SIGTERM and a NOTIFY_SOCKET of the test's own.
# One at a time (OpenNI2, see cmake/Targets.cmake); 77 = skipped, with the reason.
if(Python3_Interpreter_FOUND)
  # The databases and the recording every case starts from are made once, by the
  # fixture daemon_e2e_inputs (ctest runs it first, also for a single case with -R).
  # Under the emulator every case skips, and there is no fixture.
  set(e2e_inputs "${CMAKE_CURRENT_BINARY_DIR}/e2e-inputs")
  set(e2e_fixture "")
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    add_test(NAME daemon_e2e_inputs
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.py --inputs ${e2e_inputs})
    set_tests_properties(daemon_e2e_inputs PROPERTIES TIMEOUT 300 RESOURCE_LOCK openni2
      FIXTURES_SETUP daemon_e2e_inputs ENVIRONMENT "${DEPTHCAP_E2E_ENV}")
    set(e2e_fixture FIXTURES_REQUIRED daemon_e2e_inputs)
  endif()
  depthcap_e2e_cases(daemon_e2e e2e_test.py
    CASES help check_config config config_reload oscdump python_osc replay reload identity notify camera_later
          camera_loss recording_end leave target_options joint_model users people learned_room
    PROPERTIES ${e2e_fixture} ENVIRONMENT ${DEPTHCAP_E2E_ENV} "DEPTHCAP_E2E_INPUTS=${e2e_inputs}")

  # depthcapd with hostile config files (--check-config, start-up, SIGHUP) and --set
  # on a --target, end to end (config_e2e_test.py, with e2e_test.py's helpers).
  depthcap_e2e_cases(config_e2e config_e2e_test.py CASES check_config reload target_set fifo check_spellings target_hosts
          camera_uri shortcut_paths)
endif()
