depthcap_test(synth_test
  SOURCES people_test.cc
  DEPS depthcap_synth)
