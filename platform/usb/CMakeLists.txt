# USB camera hot-plug (libusb): Kinect v1 and Xtion arrival and removal.
depthcap_library(depthcap_usb
  SOURCES hotplug.cc
  DEPS depthcap_core PkgConfig::LIBUSB Threads::Threads)
