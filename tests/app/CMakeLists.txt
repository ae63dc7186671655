# The depthcap CLI as a technician runs it (through the emulator in a cross build).
set(DEPTHCAP_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)

add_test(NAME cli_help_lists_the_commands COMMAND depthcap help)
set_tests_properties(cli_help_lists_the_commands PROPERTIES
  PASS_REGULAR_EXPRESSION "inspect.*\n.*\n.*record")

add_test(NAME cli_bad_subject_list_is_named
  COMMAND depthcap eval-skeleton --data ${DEPTHCAP_SHARED_DATA}/msr-action3d --subjects 3,)
set_tests_properties(cli_bad_subject_list_is_named PROPERTIES
  PASS_REGULAR_EXPRESSION "--subjects: expected numbers")

# The real recordings: skipped (with the reason in the output) where they are absent.
add_test(NAME cli_eval_skeleton_on_one_real_sequence
  COMMAND depthcap eval-skeleton --data ${DEPTHCAP_SHARED_DATA}/msr-action3d --limit 1)
set_tests_properties(cli_eval_skeleton_on_one_real_sequence PROPERTIES
  PASS_REGULAR_EXPRESSION "mean joint error: [0-9.]+ mm over [1-9][0-9]* frames"
  SKIP_REGULAR_EXPRESSION "no such folder")
