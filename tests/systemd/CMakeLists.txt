depthcap_test(systemd_test SOURCES notify_test.cc log_test.cc signals_test.cc DEPS depthcap_systemd)
