depthcap_test(store_test
  SOURCES sha256_test.cc store_test.cc faults_test.cc maintain_test.cc guard_test.cc joint_model_test.cc
          write_lock_test.cc
  DEPS depthcap_store depthcap_forest depthcap_io depthcap_test_io dep::sqlite)
