depthcap_test(platform_test SOURCES atomic_file_test.cc DEPS depthcap_fs depthcap_io)
