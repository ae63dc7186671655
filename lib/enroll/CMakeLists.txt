# Enrollment: a recording (any frame source) -> one Motion for the database.
depthcap_library(depthcap_enroll
  SOURCES enroll.cc msr_source.cc performer_source.cc
  DEPS depthcap_core depthcap_io depthcap_segment depthcap_skeleton depthcap_descriptor depthcap_store depthcap_match
       depthcap_performer depthcap_synth depthcap_forest)
