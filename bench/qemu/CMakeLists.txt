# The arm64 instruction counter (insn_count.cc): a QEMU plugin for the qemu-aarch64
# that runs this cross build's programs, so it is built for the host, by the host's
# compiler, not by the cross toolchain. tools/frame-cost --arm64 loads it.
find_program(DEPTHCAP_HOST_CXX NAMES g++ c++ REQUIRED)
set(plugin ${CMAKE_CURRENT_BINARY_DIR}/libdepthcap_qemu_insn_count.so)
add_custom_command(OUTPUT ${plugin}
  COMMAND ${DEPTHCAP_HOST_CXX} -std=c++20 -O2 -fPIC -shared -fvisibility=hidden -Wall -Wextra -Werror
          ${CMAKE_CURRENT_SOURCE_DIR}/insn_count.cc -o ${plugin}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/insn_count.cc
  COMMENT "Building the host's QEMU plugin libdepthcap_qemu_insn_count.so")
add_custom_target(depthcap_qemu_insn_count ALL DEPENDS ${plugin})
set(DEPTHCAP_QEMU_INSN_COUNT ${plugin} PARENT_SCOPE)
