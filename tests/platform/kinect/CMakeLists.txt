# The Kinect v1 driver: the raw <-> mm conversion and fakenect dumps (kinect_test),
# then the driver itself through Debian's OpenNI2 and fakenect, libfreenect's replay
# library (kinect_driver_test), and the executables end to end (kinect_e2e_*).
depthcap_test(kinect_test
  SOURCES conversion_test.cc dump_test.cc
  DEPS depthcap_kinect)

# fakenect ships in libfreenect0.5 as <libdir>/fakenect/libfreenect.so.0.5: first on
# LD_LIBRARY_PATH, after the private OpenNI2 folder, it replaces libfreenect for the
# driver (also under qemu, where libdir is the arm64 one).
pkg_get_variable(DEPTHCAP_FREENECT_LIBDIR libfreenect libdir)
set(DEPTHCAP_FAKENECT_DIR ${DEPTHCAP_FREENECT_LIBDIR}/fakenect)
set(fakenect_env "LD_LIBRARY_PATH=${DEPTHCAP_OPENNI2_DIR}:${DEPTHCAP_FAKENECT_DIR}")

add_executable(kinect_driver_test driver_test.cc fakenect_child.cc performer_dump.cc)
depthcap_target_defaults(kinect_driver_test)
target_link_libraries(kinect_driver_test PRIVATE depthcap_test_main depthcap_openni depthcap_kinect
  depthcap_performer dep::openni2 ${CMAKE_DL_LIBS})
target_compile_definitions(kinect_driver_test PRIVATE DEPTHCAP_KINECT_DRIVER="$<TARGET_FILE:depthcap_kinect_driver>")
set_target_properties(kinect_driver_test PROPERTIES BUILD_RPATH ${DEPTHCAP_OPENNI2_DIR})
add_dependencies(kinect_driver_test depthcap_openni2_dir)
catch_discover_tests(kinect_driver_test
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK openni2 ENVIRONMENT "${fakenect_env}"
  DISCOVERY_TIMEOUT 120)

if(Python3_Interpreter_FOUND)
  set(e2e_env ${DEPTHCAP_E2E_ENV} "DEPTHCAP_FAKENECT_DIR=${DEPTHCAP_FAKENECT_DIR}")
  depthcap_e2e_cases(kinect_e2e kinect_e2e_test.py CASES devices record daemon missing_dump ENVIRONMENT ${e2e_env})
endif()
