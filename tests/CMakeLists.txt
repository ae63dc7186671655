# The tests, one folder per folder of the tree they test: tests/lib/<module> for
# lib/<module>, tests/platform/<module> for platform/<module>, tests/app/<executable>
# for app/<executable> (tests/app/depthcap/eval for app/depthcap/eval), tests/tools
# for tools/, tests/systemd for systemd/. A folder holds that code's Catch2 tests and
# its end-to-end tests, also those that start the executables to check it (the
# Kinect driver's, in tests/platform/kinect); an end-to-end test of what an
# executable does as a whole lives beside that executable's tests. Helpers that one
# folder's tests use live there; helpers of several folders (or of bench/, fuzz/) in
# tests/support, which tests nothing. tests/package: scripts tools/package-tests runs
# inside installed systems (not ctest tests).

# The end-to-end scripts run on this machine's Python (each folder leaves them out
# without one). depthcap_test_command(VAR target): the command line that starts
# `target` for them, through the emulator in a cross build. DEPTHCAP_E2E_ENV: the
# environment of the scripts that start depthcapd and depthcap directly, which skip
# under the emulator (DEPTHCAP_UNDER_EMULATOR=1).
find_package(Python3 COMPONENTS Interpreter)
function(depthcap_test_command var target)
  set(command "$<TARGET_FILE:${target}>")
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
    set(command "${emulator} ${command}")
  endif()
  set(${var} "${command}" PARENT_SCOPE)
endfunction()
set(DEPTHCAP_E2E_ENV "DEPTHCAPD=$<TARGET_FILE:depthcapd>" "DEPTHCAP=$<TARGET_FILE:depthcap>"
    "DEPTHCAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(APPEND DEPTHCAP_E2E_ENV "DEPTHCAP_UNDER_EMULATOR=1")
endif()
# depthcap_e2e_cases(PREFIX SCRIPT CASES a b ... [ENVIRONMENT VAR=value ...]
# [PROPERTIES ...]): for each case a test PREFIX_<case> that runs SCRIPT (in the calling
# folder) with the case's name, for the scripts that start depthcapd or depthcap: 77 =
# skipped, at most 300 s, one OpenNI2 process at a time (the lock openni2,
# cmake/Targets.cmake). ENVIRONMENT: DEPTHCAP_E2E_ENV unless given.
function(depthcap_e2e_cases prefix script)
  cmake_parse_arguments(ARG "" "" "CASES;ENVIRONMENT;PROPERTIES" ${ARGN})
  if(NOT ARG_ENVIRONMENT)
    set(ARG_ENVIRONMENT ${DEPTHCAP_E2E_ENV})
  endif()
  foreach(case ${ARG_CASES})
    add_test(NAME ${prefix}_${case} COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${case})
    set_tests_properties(${prefix}_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RESOURCE_LOCK openni2
      ${ARG_PROPERTIES} ENVIRONMENT "${ARG_ENVIRONMENT}")
  endforeach()
endfunction()

depthcap_add_module_folders()
