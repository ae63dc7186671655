depthcap_test(store_test
  SOURCES sha256_test.cc store_test.cc faults_test.cc maintain_test.cc guard_test.cc
  DEPS depthcap_store depthcap_io depthcap_test_io dep::sqlite)

# The write commands of `depthcap db` on damaged and duplicated input, end to end.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(depthcap_cmd "$<TARGET_FILE:depthcap>")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
    set(depthcap_cmd "${emulator} $<TARGET_FILE:depthcap>")
  endif()
  foreach(case damaged_writes import_duplicates)
    add_test(NAME db_cli_${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/db_cli_test.py ${case})
    set_tests_properties(db_cli_${case} PROPERTIES TIMEOUT 300 ENVIRONMENT "DEPTHCAP=${depthcap_cmd}")
  endforeach()
endif()
