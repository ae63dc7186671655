# tools/check-includes: the folder rules (README.md) on this tree, and on generated
# trees with one wrong include each, which it must refuse naming the file and line.
find_package(Python3 COMPONENTS Interpreter)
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
