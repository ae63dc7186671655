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

# A stray comma in a list option is an empty item, named, before anything is read.
add_test(NAME cli_eval_skeleton_empty_list_items
  COMMAND depthcap eval-skeleton --data nowhere --model nowhere.model --windows 400, --max-bone hands=400,)
set_tests_properties(cli_eval_skeleton_empty_list_items PROPERTIES
  PASS_REGULAR_EXPRESSION "--windows: up to 8 radii[^\n]*\n[^\n]*--max-bone: expected JOINT=MM")
# The front cue's numbers are bounded, each named.
add_test(NAME cli_eval_skeleton_front_cue_bounds
  COMMAND depthcap eval-skeleton --data nowhere --model nowhere.model --front-points 65 --front-factor 0)
set_tests_properties(cli_eval_skeleton_front_cue_bounds PROPERTIES
  PASS_REGULAR_EXPRESSION "--front-points must be 0..64[^\n]*\n[^\n]*--front-factor must be 1..1000")
add_test(NAME cli_eval_skeleton_synthetic_empty_motion
  COMMAND depthcap eval-skeleton --synthetic --motions squat,)
set_tests_properties(cli_eval_skeleton_synthetic_empty_motion PROPERTIES
  PASS_REGULAR_EXPRESSION "--motions: an empty name")

# Every command and db subcommand answers --help (the registry's or its own), and so
# does depthcapd.
if(Python3_Interpreter_FOUND)
  depthcap_test_command(depthcap_cmd depthcap)
  depthcap_test_command(depthcapd_cmd depthcapd)
  add_test(NAME cli_help_on_every_command COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_help_test.py)
  set_tests_properties(cli_help_on_every_command PROPERTIES TIMEOUT 600
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};DEPTHCAPD=${depthcapd_cmd}")

  # The write commands of `depthcap db` on damaged and duplicated input, and with a
  # joint model, end to end.
  foreach(case damaged_writes import_duplicates joint_model older_inference synthetic_joint_model
      synthetic_joint_model_bvh synthetic_list_items learn_room usage_errors db_help_layout msr_frames_refused
      msr_unpaired_depth mat_label list_names verify_names_once export_stdout)
    add_test(NAME db_cli_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/db_cli_test.py ${case})
    # The cases on an MSR Action3D sequence are skipped (77, with the reason) without it.
    set_tests_properties(db_cli_${case} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
      ENVIRONMENT "DEPTHCAP=${depthcap_cmd};DEPTHCAP_SHARED_DATA=${DEPTHCAP_SHARED_DATA}")
  endforeach()
  # learn_room enrolls from the virtual camera: one OpenNI2 process at a time.
  set_tests_properties(db_cli_learn_room PROPERTIES RESOURCE_LOCK openni2)
endif()

add_subdirectory(eval)

# depthcap devices --help names every URI form a camera can be given by (docs/kinect-v1.md).
add_test(NAME cli_devices_help_names_the_uri_forms COMMAND depthcap devices --help)
set_tests_properties(cli_devices_help_names_the_uri_forms PROPERTIES
  PASS_REGULAR_EXPRESSION "\"\" \\(empty\\) .*\n  freenect://N .*\n.*\n  VID/PID@BUS/ADDR .*\n.*\n  FILE\\.oni .*\n  depthcap-virtual:// ")

# depthcap record stopped by SIGINT or SIGTERM mid-recording (the virtual camera): no
# temporary file left, an existing output untouched, exit 128 + signal. One OpenNI2
# process at a time (the lock openni2, cmake/Targets.cmake); 77 = skipped, with the reason.
if(Python3_Interpreter_FOUND)
  depthcap_e2e_cases(record_interrupt record_interrupt_test.py CASES sigint_keep sigterm_new)
endif()

# depthcap render --people N: every person's exact joints in DIR/truth.csv, person 0's
# in DIR/skeleton.txt as before, and the bad counts and scenes refused.
if(Python3_Interpreter_FOUND)
  add_test(NAME cli_render_truth_of_several_people
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/render_truth_test.py)
  set_tests_properties(cli_render_truth_of_several_people PROPERTIES TIMEOUT 120 ENVIRONMENT "DEPTHCAP=${depthcap_cmd}")
endif()

# depthcap eval-multi on one pair of real people at different depths, 20 frames, a
# three-sequence database: both found, finite MPJPE within 10% of alone, no id switch.
# Skipped (77, with the reason) where ../shared/data is absent.
if(Python3_Interpreter_FOUND)
  add_test(NAME cli_eval_multi_one_pair COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/eval_multi_test.py)
  set_tests_properties(cli_eval_multi_one_pair PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};DEPTHCAP_SHARED_DATA=${DEPTHCAP_SHARED_DATA}")
endif()

# The command-line helpers' list parsing (compiled in here: the CLI's own).
depthcap_test(args_test SOURCES args_test.cc ${PROJECT_SOURCE_DIR}/app/depthcap/args.cc DEPS depthcap_config)

# train-pose's synthetic frames (compiled in here: they are the CLI's, not a library's).
depthcap_test(synthetic_frames_test
  SOURCES synthetic_frames_test.cc ${PROJECT_SOURCE_DIR}/app/depthcap/synthetic_frames.cc
  DEPS depthcap_forest depthcap_performer depthcap_segment depthcap_synth)
