#!/usr/bin/env python3
"""The arm64 instruction counter (bench/qemu/insn_count.cc) against a known count.

  qemu_insn_count_test.py CASE     (exit 0 pass, 1 fail, 77 skipped: no qemu-aarch64)

Needs PLUGIN (the counter, built for the host) and SPIN (tests/tools/insn_spin.cc,
built for arm64): depthcap_spin(N) retires exactly 2 N + 1 instructions of its own,
and libc's code is counted under its file.
"""
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import case_script  # noqa: E402

QEMU = ["qemu-aarch64", "-L", "/"]


def counted(work, turns):
    out = os.path.join(work, "insn.%d" % turns)
    p = subprocess.run(QEMU + ["-plugin", os.environ["PLUGIN"] + ",out=" + out, os.environ["SPIN"], str(turns)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, "insn_spin %d: exit %d: %s" % (turns, p.returncode, p.stderr[-2000:])
    counts = {}
    with open(out) as f:
        for line in f:
            count, name = line.rstrip("\n").split(" ", 1)
            if count == "total":
                counts["total"] = int(name)
            else:
                counts[name] = int(count)
    return counts


def case_spin(work):
    """The loop's function counts 2 N + 1 exactly; the whole program grows by 2 N."""
    few, many = counted(work, 1000), counted(work, 1001000)
    assert few["depthcap_spin"] == 2 * 1000 + 1, few.get("depthcap_spin")
    assert many["depthcap_spin"] == 2 * 1001000 + 1, many.get("depthcap_spin")
    # Everything else is the same program but for atol's three more digits.
    grown = many["total"] - few["total"]
    assert 2000000 <= grown <= 2000000 + 100, grown
    assert few["total"] > few["depthcap_spin"] and few["main"] > 0, few
    # Code outside the binary is named by the file that maps it: the loader, libc.
    assert any(k.startswith("@") and os.path.basename(k).startswith("libc.so") for k in few), few
    assert sum(v for k, v in many.items() if k != "total") == many["total"], "the functions do not add up to the total"


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(case_script.run_in_temp_dir(CASES, "depthcap-qemu-insn-",
                                         "qemu-aarch64 is not installed (tools/deps --arm64 installs qemu-user)"
                                         if shutil.which(QEMU[0]) is None else None))
