depthcap_test(contour_test SOURCES contour_test.cc opencv_serial.cc DEPS depthcap_contour)
