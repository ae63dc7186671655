# OSC encoding, decoded again (depthcap_test_osc, tests/support); end to end through
# receivers we did not write (liblo's oscdump, python-osc) and through
# tools/depthcap-watch.

depthcap_test(osc_test SOURCES encoder_test.cc DEPS depthcap_osc depthcap_test_osc)

add_executable(osc_fixture_sender osc_fixture_sender.cc ${PROJECT_SOURCE_DIR}/tests/support/osc_fixture.cc)
depthcap_target_defaults(osc_fixture_sender)
target_link_libraries(osc_fixture_sender PRIVATE depthcap_osc depthcap_net)

# End to end through receivers we did not write, and through tools/depthcap-watch. The
# sender runs under the emulator in a cross build; Python and oscdump run natively.
# 77 = skipped (oscdump, python-osc or Pure Data missing; the output says which and why).
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
depthcap_test_command(osc_sender_cmd osc_fixture_sender)
# The test virtualenv tools/deps makes (python-osc).
set(DEPTHCAP_TEST_PYTHON "${PROJECT_SOURCE_DIR}/.venv-test/bin/python" CACHE FILEPATH
    "Python with the test-only packages (tools/deps makes .venv-test)")
foreach(case oscdump_depthcap oscdump_osceleton oscdump_touchdesigner
             pythonosc_depthcap pythonosc_osceleton pythonosc_touchdesigner
             watch_once watch_count watch_timeout watch_wrong_profile pd_depthcap)
  add_test(NAME osc_receiver_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/receivers_test.py ${case})
  set_tests_properties(osc_receiver_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT "OSC_FIXTURE_SENDER=${osc_sender_cmd};DEPTHCAP_WATCH=${PROJECT_SOURCE_DIR}/tools/depthcap-watch;DEPTHCAP_TEST_PYTHON=${DEPTHCAP_TEST_PYTHON}")
endforeach()
