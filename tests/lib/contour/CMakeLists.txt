depthcap_test(contour_test SOURCES contour_test.cc DEPS depthcap_contour)
