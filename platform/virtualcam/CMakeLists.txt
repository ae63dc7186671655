# The virtual camera: an OpenNI2 driver of our own that plays recordings (lib/io)
# and the synthetic performer (lib/performer) as a live depth camera.
#
# depthcap_virtualcam: URI parsing and the frame providers (no OpenNI2).
# depthcap_virtual_driver: the driver module, libDepthcapVirtual.so.0.
# depthcap_openni2_dir: a private OpenNI2 in the build tree (docs/virtual-camera.md):
#   <build>/openni2/libOpenNI2.so.0                  a copy of the system library
#   <build>/openni2/OpenNI2/Drivers/libDepthcapVirtual.so.0
#   <build>/openni2/OpenNI2/Drivers/libOniFile.so.0  -> the system .oni player
#   <build>/openni2/OpenNI2/Drivers/libDepthcapKinect.so.0  (platform/kinect)
# OpenNI2 loads drivers from the folder beside the libOpenNI2.so.0 it was loaded
# from, so executables with this folder first in their run path see exactly these.
depthcap_library(depthcap_virtualcam
  SOURCES uri.cc recording_provider.cc performer_provider.cc
  DEPS depthcap_io depthcap_performer)

get_target_property(DEPTHCAP_OPENNI2_INCLUDE dep::openni2 INTERFACE_INCLUDE_DIRECTORIES)
get_filename_component(DEPTHCAP_SYSTEM_OPENNI2 "${dep__openni2_OpenNI2_LIB}" REALPATH)
get_filename_component(DEPTHCAP_SYSTEM_OPENNI2_LIBDIR "${DEPTHCAP_SYSTEM_OPENNI2}" DIRECTORY)
set(DEPTHCAP_OPENNI2_DIR ${CMAKE_BINARY_DIR}/openni2 CACHE INTERNAL "private OpenNI2 folder of the build tree")
set(DEPTHCAP_DRIVERS_DIR ${DEPTHCAP_OPENNI2_DIR}/OpenNI2/Drivers)

add_library(depthcap_virtual_driver MODULE virtual_driver.cc virtual_device.cc virtual_stream.cc)
depthcap_target_defaults(depthcap_virtual_driver)
target_include_directories(depthcap_virtual_driver SYSTEM PRIVATE ${DEPTHCAP_OPENNI2_INCLUDE})
target_link_libraries(depthcap_virtual_driver PRIVATE depthcap_virtualcam depthcap_oni_driver Threads::Threads)
set_target_properties(depthcap_virtual_driver PROPERTIES
  PREFIX "lib" OUTPUT_NAME "DepthcapVirtual" SUFFIX ".so.0"
  LIBRARY_OUTPUT_DIRECTORY ${DEPTHCAP_DRIVERS_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(depthcap_virtual_driver PRIVATE -Wl,--no-undefined -Wl,--exclude-libs,ALL)

add_custom_command(
  OUTPUT ${DEPTHCAP_OPENNI2_DIR}/libOpenNI2.so.0 ${DEPTHCAP_DRIVERS_DIR}/libOniFile.so.0
  COMMAND ${CMAKE_COMMAND} -E make_directory ${DEPTHCAP_DRIVERS_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy ${DEPTHCAP_SYSTEM_OPENNI2} ${DEPTHCAP_OPENNI2_DIR}/libOpenNI2.so.0
  COMMAND ${CMAKE_COMMAND} -E create_symlink ${DEPTHCAP_SYSTEM_OPENNI2_LIBDIR}/OpenNI2/Drivers/libOniFile.so.0
          ${DEPTHCAP_DRIVERS_DIR}/libOniFile.so.0
  DEPENDS ${DEPTHCAP_SYSTEM_OPENNI2}
  COMMENT "Private OpenNI2 folder with the virtual camera driver")
add_custom_target(depthcap_openni2_dir ALL
  DEPENDS ${DEPTHCAP_OPENNI2_DIR}/libOpenNI2.so.0 ${DEPTHCAP_DRIVERS_DIR}/libOniFile.so.0 depthcap_virtual_driver)
if(TARGET depthcap_kinect_driver)
  add_dependencies(depthcap_openni2_dir depthcap_kinect_driver)
endif()

# An installed system uses the system's OpenNI2 and its drivers folder. A component
# (and a package, depthcap-virtualcam) of its own: wherever it is installed, OpenNI2
# lists the synthetic performer first, so an appliance that should open its real
# camera (camera.uri = "") must not have it.
install(TARGETS depthcap_virtual_driver LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/OpenNI2/Drivers
        COMPONENT virtualcam)
