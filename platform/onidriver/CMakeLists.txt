# What the project's OpenNI2 drivers (platform/virtualcam, platform/kinect) share:
# header-only helpers for the driver side of OpenNI2's driver API.
add_library(depthcap_oni_driver INTERFACE)
