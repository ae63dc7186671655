# Catch2 tests mirroring lib/ and platform/, plus end-to-end tests.
add_library(depthcap_test_main STATIC support/test_main.cc support/shared_data.cc)
target_link_libraries(depthcap_test_main PUBLIC Catch2::Catch2)
target_include_directories(depthcap_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(depthcap_test_main PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

depthcap_test(core_test SOURCES lib/core_test.cc DEPS depthcap_core)

depthcap_add_module_folders()
