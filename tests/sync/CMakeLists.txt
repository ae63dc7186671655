# tools/depthcap-sync end to end: local folders, injected faults and a real sshd on
# 127.0.0.1 (each case is one ctest test; 77 = skipped, e.g. no sshd or not root).
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  return()
endif()
set(depthcap_cmd "$<TARGET_FILE:depthcap>")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
  set(depthcap_cmd "${emulator} $<TARGET_FILE:depthcap>")
endif()
foreach(case local cut_transfer corrupt_transfer corrupt_source newer_schema reload_failure full_disk
             reader_during_swap ssh)
  add_test(NAME sync_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sync_test.py ${case})
  set_tests_properties(sync_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "DEPTHCAP=${depthcap_cmd};SYNC=${PROJECT_SOURCE_DIR}/tools/depthcap-sync")
endforeach()
