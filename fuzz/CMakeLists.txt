# Fuzz targets for every reader of outside input (docs/fuzzing.md), one libFuzzer
# executable per line of fuzz/targets, and depthcap_fuzz_seeds, the seed corpus
# generator. Built by tools/fuzz in its own build folder (fuzz/sanitizers.cmake).
set(DEPTHCAP_FUZZ_TARGETS_FILE ${CMAKE_CURRENT_SOURCE_DIR}/targets)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DEPTHCAP_FUZZ_TARGETS_FILE})
file(STRINGS ${DEPTHCAP_FUZZ_TARGETS_FILE} depthcap_fuzz_lines REGEX "^[a-z]")

# The crafted-.mat writer of the tests, also when the tests are not configured.
if(NOT TARGET depthcap_test_io)
  add_library(depthcap_test_io STATIC ${PROJECT_SOURCE_DIR}/tests/support/mat_writer.cc)
  depthcap_target_defaults(depthcap_test_io)
  target_link_libraries(depthcap_test_io PUBLIC dep::matio ZLIB::ZLIB)
endif()

add_library(depthcap_fuzz_input STATIC fuzz_input.cc)
depthcap_target_defaults(depthcap_fuzz_input)

# What each target's reader lives in.
set(depthcap_fuzz_deps_mat depthcap_io)
set(depthcap_fuzz_deps_msr_skeleton depthcap_io)
set(depthcap_fuzz_deps_raw_u16 depthcap_io)
set(depthcap_fuzz_deps_bvh depthcap_performer)
set(depthcap_fuzz_deps_config depthcap_config)
set(depthcap_fuzz_deps_config_override depthcap_config)
set(depthcap_fuzz_deps_db_import depthcap_store)
set(depthcap_fuzz_deps_virtualcam_uri depthcap_virtualcam)

set(depthcap_fuzzers "")
foreach(line IN LISTS depthcap_fuzz_lines)
  string(REGEX MATCH "^[a-z0-9_]+" name "${line}")
  if(NOT DEFINED depthcap_fuzz_deps_${name})
    message(FATAL_ERROR "fuzz/targets: ${name} has no libraries in fuzz/CMakeLists.txt")
  endif()
  add_executable(${name}_fuzz ${name}_fuzz.cc)
  depthcap_target_defaults(${name}_fuzz)
  target_link_libraries(${name}_fuzz PRIVATE depthcap_fuzz_input ${depthcap_fuzz_deps_${name}})
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  list(APPEND depthcap_fuzzers ${name}_fuzz)
endforeach()

add_executable(depthcap_fuzz_seeds seed_corpus.cc)
depthcap_target_defaults(depthcap_fuzz_seeds)
target_link_libraries(depthcap_fuzz_seeds PRIVATE depthcap_io depthcap_test_io depthcap_performer
  depthcap_config depthcap_store depthcap_virtualcam)

add_custom_target(depthcap_fuzz DEPENDS ${depthcap_fuzzers} depthcap_fuzz_seeds)
