# OSC encoding, decoded again with oscpack's parser; end to end through receivers we
# did not write (liblo's oscdump, python-osc) and through tools/depthcap-watch.
add_library(depthcap_test_osc STATIC decode.cc fixture.cc)
depthcap_target_defaults(depthcap_test_osc)
target_link_libraries(depthcap_test_osc PUBLIC depthcap_osc Catch2::Catch2 dep::oscpack)

depthcap_test(osc_test SOURCES encoder_test.cc DEPS depthcap_osc depthcap_test_osc)

add_executable(osc_fixture_sender osc_fixture_sender.cc fixture.cc)
depthcap_target_defaults(osc_fixture_sender)
target_link_libraries(osc_fixture_sender PRIVATE depthcap_osc depthcap_net)
