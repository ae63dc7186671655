# depthcap eval as a library: the CLI's command (cmd_eval.cc) and tests/app/depthcap/eval link it.
add_library(depthcap_eval STATIC
  ablation.cc actions.cc cache.cc experiments.cc fusion.cc load.cc options.cc plots.cc report.cc run.cc setup.cc
  tally.cc untaken.cc variants.cc)
depthcap_target_defaults(depthcap_eval)
# Every library target of lib/ and platform/ (depthcap_library records them).
get_property(DEPTHCAP_LIBS GLOBAL PROPERTY DEPTHCAP_LIBRARIES)
target_link_libraries(depthcap_eval PUBLIC ${DEPTHCAP_LIBS})
