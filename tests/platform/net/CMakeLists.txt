# UdpSender over real UDP on 127.0.0.1 (and loopback multicast), with sockets of the
# tests' own.
depthcap_test(net_test SOURCES udp_sender_test.cc DEPS depthcap_net depthcap_osc depthcap_test_osc)
if(CMAKE_CROSSCOMPILING_EMULATOR)
  # Options qemu does not emulate are reported, not failed (udp_sender_test.cc).
  target_compile_definitions(net_test PRIVATE DEPTHCAP_TESTS_RUN_UNDER_EMULATOR=1)
endif()
