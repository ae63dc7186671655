# Enrollment: a recording (any frame source) -> one Motion for the database.
depthcap_library(depthcap_enroll
  SOURCES enroll.cc msr_source.cc
  DEPS depthcap_core depthcap_io depthcap_segment depthcap_descriptor depthcap_store)
