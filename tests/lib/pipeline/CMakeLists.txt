depthcap_test(pipeline_test
  SOURCES presence_test.cc pipeline_test.cc
  DEPS depthcap_pipeline depthcap_enroll depthcap_forest)
