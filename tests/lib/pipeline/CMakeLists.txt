depthcap_test(pipeline_test
  SOURCES presence_test.cc pipeline_test.cc
  DEPS depthcap_pipeline depthcap_enroll depthcap_forest depthcap_test_pipeline)
depthcap_test(multi_pipeline_test
  SOURCES multi_pipeline_test.cc
  DEPS depthcap_pipeline depthcap_enroll depthcap_test_pipeline)
