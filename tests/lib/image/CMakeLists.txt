depthcap_test(image_test SOURCES png_test.cc DEPS depthcap_image ZLIB::ZLIB)
