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

# Synthetic frames with exact joints (no files needed): the whole report, and an honest
# bound on the torso (deterministic for the seed: 142 mm median at the time of writing).
add_test(NAME cli_eval_skeleton_synthetic
  COMMAND depthcap eval-skeleton --synthetic --frames 4 --seed 1)
set_tests_properties(cli_eval_skeleton_synthetic PROPERTIES
  PASS_REGULAR_EXPRESSION "person not found on [0-9]+\nmedian torso error: ([0-9]|[1-9][0-9]|1[0-4][0-9])\\.[0-9] mm\n.*\nidle +4 ")

add_test(NAME cli_eval_skeleton_synthetic_bad_motion
  COMMAND depthcap eval-skeleton --synthetic --motions wave)
set_tests_properties(cli_eval_skeleton_synthetic_bad_motion PROPERTIES
  PASS_REGULAR_EXPRESSION "no synthetic motion 'wave'")

# tools/dtw-compare's data writer and reader agree, and depthcap bench --dtw reads the
# same file and matches a plain Python eq. 8 (no dtaidistance needed).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(depthcap_cmd "$<TARGET_FILE:depthcap>")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
    set(depthcap_cmd "${emulator} $<TARGET_FILE:depthcap>")
  endif()
  # Every command and db subcommand answers --help (the registry's or its own), and
  # so does depthcapd.
  set(depthcapd_cmd "$<TARGET_FILE:depthcapd>")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(depthcapd_cmd "${emulator} $<TARGET_FILE:depthcapd>")
  endif()
  add_test(NAME cli_help_on_every_command COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_help_test.py)
  set_tests_properties(cli_help_on_every_command PROPERTIES TIMEOUT 600
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};DEPTHCAPD=${depthcapd_cmd}")
  add_test(NAME dtw_compare_self_test
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/dtw-compare --self-test --depthcap "${depthcap_cmd}")
  set_tests_properties(dtw_compare_self_test PROPERTIES PASS_REGULAR_EXPRESSION "self-test: 28 pairs agree")
endif()

# depthcap record stopped by SIGINT or SIGTERM mid-recording (the virtual camera): no
# temporary file left, an existing output untouched, exit 128 + signal. One at a time
# (OpenNI2, see cmake/Targets.cmake); 77 = skipped, with the reason.
if(Python3_Interpreter_FOUND)
  set(record_interrupt_env "DEPTHCAP=$<TARGET_FILE:depthcap>")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(record_interrupt_env "${record_interrupt_env};DEPTHCAP_UNDER_EMULATOR=1")
  endif()
  foreach(case sigint_keep sigterm_new)
    add_test(NAME record_interrupt_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/record_interrupt_test.py ${case})
    set_tests_properties(record_interrupt_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE
      ENVIRONMENT "${record_interrupt_env}")
  endforeach()
endif()
