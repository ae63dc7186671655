# The fuzz build (DEPTHCAP_FUZZ=ON, clang; tools/fuzz): every target is compiled with
# libFuzzer's coverage and AddressSanitizer + UndefinedBehaviorSanitizer, and any
# undefined behaviour stops the run (a crash libFuzzer records). Included before lib/
# so that the libraries the fuzzers link are instrumented too.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DEPTHCAP_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang (tools/fuzz does)")
endif()
set(DEPTHCAP_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-fsanitize=fuzzer-no-link ${DEPTHCAP_SANITIZERS})
add_link_options(${DEPTHCAP_SANITIZERS})
# The project's warning set is GCC's. Two clang diagnostics GCC lacks are off here:
# clang's -Wconversion includes -Wsign-conversion (GCC's does not, for C++), and
# -Wstring-concatenation flags lib/store's two-statement migration, meant as one string.
list(APPEND DEPTHCAP_WARNINGS -Wno-sign-conversion -Wno-string-concatenation)
# Build type Fuzz (tools/fuzz): optimised enough to run fast and quick to compile,
# with asserts on (in depthcap a broken invariant is an assert).
set(CMAKE_C_FLAGS_FUZZ "-O1 -g")
set(CMAKE_CXX_FLAGS_FUZZ "-O1 -g")
