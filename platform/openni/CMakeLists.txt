# OpenNI2: the frame source (any device, .oni files, the virtual camera), the
# recorder behind `depthcap record`, and what OpenNI2 sees (`depthcap devices`).
depthcap_library(depthcap_openni
  SOURCES oni_status.cc runtime.cc frame_source.cc recorder.cc oni_recording.cc
  DEPS depthcap_core depthcap_fs depthcap_io dep::openni2 ${CMAKE_DL_LIBS})

# Enrollment from OpenNI2 sources (depthcap db enroll --oni / --uri).
depthcap_library(depthcap_openni_enroll
  SOURCES enroll_source.cc
  DEPS depthcap_openni depthcap_enroll)
