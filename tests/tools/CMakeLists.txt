# tools/ scripts.
#
# tools/check-includes: the folder rules (README.md) on this tree, and on generated
# trees with one wrong include each, which it must refuse naming the file and line.
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(DEPTHCAP_CHECK_INCLUDES ${PROJECT_SOURCE_DIR}/tools/check-includes)
add_test(NAME check_includes_tree COMMAND ${Python3_EXECUTABLE} ${DEPTHCAP_CHECK_INCLUDES} ${PROJECT_SOURCE_DIR})
set_tests_properties(check_includes_tree PROPERTIES PASS_REGULAR_EXPRESSION "check-includes: ok")
foreach(case good_tree_passes not_a_tree lib_includes_platform lib_includes_app platform_includes_app
             lib_includes_device_header lib_includes_unlinked_module platform_includes_unlinked_module
             app_includes_tests)
  add_test(NAME check_includes_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.py ${case})
  set_tests_properties(check_includes_${case} PROPERTIES TIMEOUT 120
    ENVIRONMENT "CHECK=${DEPTHCAP_CHECK_INCLUDES}")
endforeach()

# tools/dtw-compare's data writer and reader agree, and depthcap bench --dtw reads the
# same file and matches a plain Python eq. 8 (no dtaidistance needed).
depthcap_test_command(depthcap_cmd depthcap)
add_test(NAME dtw_compare_self_test
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/dtw-compare --self-test --depthcap "${depthcap_cmd}")
set_tests_properties(dtw_compare_self_test PROPERTIES PASS_REGULAR_EXPRESSION "self-test: 28 pairs agree")

# tools/depthcap-sync end to end: local folders, injected faults and a real sshd on
# 127.0.0.1 (each case is one ctest test; 77 = skipped, e.g. no sshd or not root).
foreach(case local cut_transfer corrupt_transfer corrupt_source newer_schema reload_failure full_disk
             reader_during_swap ssh joint_model inventory_defaults bad_files)
  add_test(NAME sync_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sync_test.py ${case})
  set_tests_properties(sync_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};SYNC=${PROJECT_SOURCE_DIR}/tools/depthcap-sync")
endforeach()

# tools/soak for 24 s: SIGHUPs with good and bad databases and configs (the deep
# TOML among them), a receiver coming and going; its PASS/FAIL verdict. Native only.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME soak_short
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/soak --build ${PROJECT_BINARY_DIR}
                   --minutes 0.4 --step 3)
  set_tests_properties(soak_short PROPERTIES TIMEOUT 300 RESOURCE_LOCK openni2)
endif()

# tools/make-load-db: a large database from a small one's motions, accepted by db
# verify, the same identity every run; an existing output, a missing source and
# --frames below 1 refused; --joint-model stores the model file, a missing or bad one
# refused in one line.
# Native only: the script runs depthcap as one executable.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME make_load_db COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_load_db_test.py)
  set_tests_properties(make_load_db PROPERTIES TIMEOUT 300
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};MAKE_LOAD_DB=${PROJECT_SOURCE_DIR}/tools/make-load-db")
endif()

# tools/frame-cost: depthcapd under callgrind on the virtual camera, with and without
# a joint model (77 = skipped: no valgrind). Native only: valgrind does not run the
# arm64 build under qemu.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME frame_cost_live_skeletons
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/frame_cost_test.py live_skeletons)
  set_tests_properties(frame_cost_live_skeletons PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK openni2
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};BUILD=${PROJECT_BINARY_DIR};FRAME_COST=${PROJECT_SOURCE_DIR}/tools/frame-cost")
endif()

# The arm64 build's instruction counter (bench/qemu): exact on a loop of known
# instructions, and tools/frame-cost --arm64 on depthcapd (77 = skipped: no qemu-aarch64).
if(DEFINED DEPTHCAP_QEMU_INSN_COUNT)
  add_executable(insn_spin insn_spin.cc)
  add_test(NAME qemu_insn_count_spin COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/qemu_insn_count_test.py spin)
  set_tests_properties(qemu_insn_count_spin PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120
    ENVIRONMENT "PLUGIN=${DEPTHCAP_QEMU_INSN_COUNT};SPIN=$<TARGET_FILE:insn_spin>")
  add_test(NAME frame_cost_arm64 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/frame_cost_test.py arm64)
  set_tests_properties(frame_cost_arm64 PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK openni2
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};BUILD=${PROJECT_BINARY_DIR};FRAME_COST=${PROJECT_SOURCE_DIR}/tools/frame-cost")
endif()
