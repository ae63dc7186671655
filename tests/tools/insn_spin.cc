// An arm64 program whose instruction count is known: depthcap_spin(N) runs a loop of
// exactly two instructions a turn (subs, b.ne) and returns, 2 N + 1 instructions of
// its own. The oracle of bench/qemu/insn_count.cc (qemu_insn_count_test.py).
//
//   insn_spin N      (N >= 1 turns; no output)
#include <cstdlib>

extern "C" __attribute__((noinline)) void depthcap_spin(long turns) {
  asm volatile("1: subs %0, %0, #1\n\tb.ne 1b" : "+r"(turns) : : "cc");
}

int main(int argc, char** argv) {
  const long turns = argc > 1 ? std::atol(argv[1]) : 1;
  depthcap_spin(turns > 0 ? turns : 1);
  return 0;
}
