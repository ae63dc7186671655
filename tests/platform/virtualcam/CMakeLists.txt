# The virtual camera's URIs (no OpenNI2; the driver itself is tested through OpenNI2
# in tests/platform/openni).
depthcap_test(virtualcam_uri_test SOURCES uri_test.cc DEPS depthcap_virtualcam)
# The synthetic performer's frames as the camera plays them, one person and several.
depthcap_test(virtualcam_provider_test SOURCES provider_test.cc DEPS depthcap_virtualcam)
