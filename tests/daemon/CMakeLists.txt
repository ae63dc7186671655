# depthcapd: the mailbox, capture thread, service loop, options and USB hot-plug
# (unit tests with fake cameras), then end to end (daemon_e2e_*, below).
depthcap_test(daemon_test
  SOURCES fake_source.cc mailbox_test.cc capture_test.cc service_test.cc options_test.cc hotplug_test.cc
  DEPS depthcapd_core depthcap_enroll)
