# The frame source, the recorder and the enrolment source through OpenNI2 and the
# virtual camera driver, against the build tree's private OpenNI2 folder (natively
# and under qemu).
depthcap_test(openni_test
  SOURCES test_recordings.cc frame_source_test.cc recorder_test.cc recorder_output_test.cc errors_test.cc
          real_data_test.cc enroll_source_test.cc
  DEPS depthcap_openni depthcap_openni_enroll depthcap_virtualcam depthcap_io depthcap_test_io dep::openni2
  OPENNI2)
