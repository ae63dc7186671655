# The Kinect v1: an OpenNI2 driver of our own over libfreenect's C API
# (docs/kinect-v1.md).
#
# depthcap_kinect: the raw 11-bit <-> mm conversion, freenect:// URIs and fakenect
#   dumps (writing and checking them); no OpenNI2, no libfreenect.
# depthcap_kinect_driver: the driver module, libDepthcapKinect.so.0, linked against
#   libfreenect.so.0.5 (Debian's libfreenect0.5; fakenect, its replay library, has
#   the same soname). Built into the build tree's private OpenNI2 drivers folder
#   beside the virtual camera (platform/virtualcam/CMakeLists.txt); installed into
#   the system's OpenNI2 drivers folder (component "kinect", package depthcap-kinect).
depthcap_library(depthcap_kinect
  SOURCES raw_depth.cc uri.cc fakenect_dump.cc
  DEPS depthcap_core depthcap_fs)

pkg_check_modules(FREENECT REQUIRED IMPORTED_TARGET libfreenect)
get_target_property(DEPTHCAP_KINECT_OPENNI2_INCLUDE dep::openni2 INTERFACE_INCLUDE_DIRECTORIES)
# The same folder DEPTHCAP_OPENNI2_DIR names (platform/virtualcam, configured after this one).
set(DEPTHCAP_KINECT_DRIVERS_DIR ${CMAKE_BINARY_DIR}/openni2/OpenNI2/Drivers)

add_library(depthcap_kinect_driver MODULE kinect_driver.cc kinect_device.cc kinect_stream.cc freenect_library.cc)
depthcap_target_defaults(depthcap_kinect_driver)
target_include_directories(depthcap_kinect_driver SYSTEM PRIVATE ${DEPTHCAP_KINECT_OPENNI2_INCLUDE})
target_link_libraries(depthcap_kinect_driver PRIVATE depthcap_kinect depthcap_oni_driver PkgConfig::FREENECT Threads::Threads ${CMAKE_DL_LIBS})
set_target_properties(depthcap_kinect_driver PROPERTIES
  PREFIX "lib" OUTPUT_NAME "DepthcapKinect" SUFFIX ".so.0"
  LIBRARY_OUTPUT_DIRECTORY ${DEPTHCAP_KINECT_DRIVERS_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(depthcap_kinect_driver PRIVATE -Wl,--no-undefined -Wl,--exclude-libs,ALL)

include(GNUInstallDirs)
install(TARGETS depthcap_kinect_driver
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/OpenNI2/Drivers COMPONENT kinect)
