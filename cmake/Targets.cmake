# Helpers that give every depthcap target the same flags and the repository root as
# include root, so includes read as "lib/segment/...", "platform/...": the arrows of
# the data path are visible in every #include. The root being everyone's include
# directory, the compiler alone would accept any arrow: tools/check-includes (run by
# ctest, tests/tools) refuses those against the folder rules and the DEPS below.
set(DEPTHCAP_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(DEPTHCAP_WERROR)
  list(APPEND DEPTHCAP_WARNINGS -Werror)
endif()
# Float results (skeletons in mm, evaluation) must not depend on whether the compiler
# fuses a*b+c: arm64 GCC does so by default, x86-64 without FMA cannot.
set(DEPTHCAP_FLOAT_FLAGS -ffp-contract=off)

function(depthcap_target_defaults target)
  target_compile_options(${target} PRIVATE ${DEPTHCAP_WARNINGS} ${DEPTHCAP_FLOAT_FLAGS})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# The libraries every frame runs through, compiled with -O3 but in Debug builds (the
# vectoriser on the per-pixel and per-feature loops, also in Debian's build, whose
# -O2 comes first; docs/daemon.md, "Cost per frame"). Integer results and, with
# -ffp-contract=off, float ones are the same as at -O2. The other libraries stay at
# -O2: GCC 12 warns falsely (-Wrestrict) in std::string code at -O3, and lib/skeleton's
# morphological skeleton measured more instructions there.
set(DEPTHCAP_PER_FRAME_LIBRARIES depthcap_segment depthcap_contour depthcap_descriptor depthcap_forest
    depthcap_match depthcap_pose depthcap_fixed)

# depthcap_library(NAME SOURCES a.cc b.cc DEPS dep1 dep2)
function(depthcap_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  depthcap_target_defaults(${name})
  if(name IN_LIST DEPTHCAP_PER_FRAME_LIBRARIES)
    target_compile_options(${name} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
  endif()
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  set_property(GLOBAL APPEND PROPERTY DEPTHCAP_LIBRARIES ${name})
endfunction()

# depthcap_test(NAME SOURCES a_test.cc DEPS lib1 lib2 [OPENNI2] [ENVIRONMENT VAR=value])
# One Catch2 binary per unit; every TEST_CASE becomes a ctest test. Exit code 77 means
# "skipped" (tests that need ../shared/data use it when the data is absent).
# OPENNI2: the test runs against the build tree's private OpenNI2 folder (the virtual
# camera driver and the .oni player, platform/virtualcam/CMakeLists.txt), by run path
# and by LD_LIBRARY_PATH (also under qemu, where the folder holds the arm64 library).
function(depthcap_test name)
  cmake_parse_arguments(ARG "OPENNI2" "" "SOURCES;DEPS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  depthcap_target_defaults(${name})
  target_link_libraries(${name} PRIVATE depthcap_test_main ${ARG_DEPS})
  set(environment ${ARG_ENVIRONMENT})
  set(lock "")
  if(ARG_OPENNI2)
    # One OpenNI2 process at a time (the lock `openni2`, shared with the end-to-end
    # tests that start depthcapd or depthcap record): Debian's libOniFile player crashed
    # now and then when two test processes played and recorded at once (never seen one
    # at a time). Tests without OpenNI2 run beside them.
    set(lock RESOURCE_LOCK openni2)
    set_target_properties(${name} PROPERTIES BUILD_RPATH ${DEPTHCAP_OPENNI2_DIR})
    add_dependencies(${name} depthcap_openni2_dir)
    list(APPEND environment "LD_LIBRARY_PATH=${DEPTHCAP_OPENNI2_DIR}")
  endif()
  if(environment)
    catch_discover_tests(${name}
      PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 ${lock} ENVIRONMENT "${environment}"
      DISCOVERY_TIMEOUT 120)
  else()
    catch_discover_tests(${name}
      PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
      DISCOVERY_TIMEOUT 120)
  endif()
endfunction()

# Adds every sub-folder of the current folder that has a CMakeLists.txt (the modules
# of lib/, platform/, tests/). Targets link by name, so the order does not matter.
macro(depthcap_add_module_folders)
  file(GLOB depthcap_children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT depthcap_children)
  foreach(child IN LISTS depthcap_children)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endmacro()
