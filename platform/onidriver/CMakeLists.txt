# What the project's OpenNI2 drivers (platform/virtualcam, platform/kinect) share on
# the driver side of OpenNI2's driver API: property answers (property_answer.h), the
# fixed-mode depth stream (depth_stream.h), the one-sensor device (depth_device.h)
# and the driver module's plumbing (driver.h). Linked into both driver modules only;
# OpenNI2's headers, not its library (a driver is loaded by libOpenNI2).
get_target_property(DEPTHCAP_ONI_DRIVER_OPENNI2_INCLUDE dep::openni2 INTERFACE_INCLUDE_DIRECTORIES)
add_library(depthcap_oni_driver STATIC depth_stream.cc depth_device.cc driver.cc)
depthcap_target_defaults(depthcap_oni_driver)
target_include_directories(depthcap_oni_driver SYSTEM PUBLIC ${DEPTHCAP_ONI_DRIVER_OPENNI2_INCLUDE})
