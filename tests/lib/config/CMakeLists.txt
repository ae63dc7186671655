depthcap_test(config_test SOURCES config_test.cc override_test.cc limits_test.cc DEPS depthcap_config)
# The example config is read from the source tree.
target_compile_definitions(config_test PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
