# Helpers shared by the tests of several folders; no tests of their own.
# depthcap_test_main: Catch2's main (test_main.cc) and the real recordings' folder
# (shared_data.h), linked into every test binary by depthcap_test.
add_library(depthcap_test_main STATIC test_main.cc shared_data.cc)
target_link_libraries(depthcap_test_main PUBLIC Catch2::Catch2 dep::opencv)
target_include_directories(depthcap_test_main PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(depthcap_test_main PRIVATE DEPTHCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# depthcap_test_io: crafted MATLAB files, as MSR Action3D's (mat_writer.h).
add_library(depthcap_test_io STATIC mat_writer.cc)
depthcap_target_defaults(depthcap_test_io)
target_link_libraries(depthcap_test_io PUBLIC dep::matio ZLIB::ZLIB)

# depthcap_test_osc: the OSC fixture sequence (osc_fixture.h) and datagrams decoded
# with a strict reader of our own everywhere and oscpack's parser as a second opinion
# on x86-64 (Debian's oscpack asserts on arm64; lib/osc/messages.h).
add_library(depthcap_test_osc STATIC osc_decode.cc osc_fixture.cc)
depthcap_target_defaults(depthcap_test_osc)
target_link_libraries(depthcap_test_osc PUBLIC depthcap_osc Catch2::Catch2)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(depthcap_test_osc PUBLIC dep::oscpack)
endif()

# depthcap_test_pipeline: LivePipeline, the single-person pipeline MultiPipeline is
# compared with (live_pipeline.h).
add_library(depthcap_test_pipeline STATIC live_pipeline.cc)
depthcap_target_defaults(depthcap_test_pipeline)
target_link_libraries(depthcap_test_pipeline PUBLIC depthcap_pipeline)
