# Catch2 tests mirroring lib/ and platform/, plus end-to-end tests.
add_library(depthcap_test_main STATIC support/test_main.cc support/shared_data.cc)
target_link_libraries(depthcap_test_main PUBLIC Catch2::Catch2)
target_include_directories(depthcap_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(depthcap_test_main PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

depthcap_test(core_test SOURCES lib/core_test.cc DEPS depthcap_core)

foreach(module io performer segment contour descriptor skeleton image eval platform app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
