# The learned per-pixel joint estimator: depth-comparison features, an offset-voting
# regression forest, its training and its byte format. Integer arithmetic throughout
# the inference path, so results are bit-identical on x86-64 and arm64.
depthcap_library(depthcap_forest
  SOURCES patch.cc forest.cc estimate.cc train.cc model_bytes.cc
  DEPS depthcap_core depthcap_fixed)
