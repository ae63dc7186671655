depthcap_test(forest_test
  SOURCES features_test.cc model_bytes_test.cc train_test.cc
  DEPS depthcap_forest depthcap_performer)
