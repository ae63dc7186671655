#!/usr/bin/env python3
"""tools/frame-cost end to end: depthcapd under callgrind on the virtual camera, and
the arm64 build under qemu-aarch64 with the instruction counter (bench/qemu).

  frame_cost_test.py CASE     (exit 0 pass, 1 fail, 77 skipped: no valgrind, or for
                               arm64 no qemu-aarch64)

Needs DEPTHCAP (the depthcap command), BUILD (the build tree whose depthcap and
depthcapd the script runs) and FRAME_COST (the script).
A database of the synthetic squat, without and with a joint model (written from its
byte format, tests/support/joint_model_file.py): the table names the live skeleton
that ran, its stages are nested as the data path nests them, and two runs agree. On
arm64 (BUILD the cross build, DEPTHCAP under qemu): the functions' rows add up to the
whole process, the pipeline's functions are among them, and two runs agree.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import case_script  # noqa: E402
from joint_model_file import tiny_joint_model  # noqa: E402

DEPTHCAP = shlex.split(os.environ["DEPTHCAP"])
CAMERA = "depthcap-virtual://synthetic?motion=squat"


def run(argv):
    p = subprocess.run(argv, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, "%s: exit %d: %s" % (" ".join(argv), p.returncode, p.stderr[-2000:])
    return p.stdout


def frame_cost(database, frames="2,4", options=()):
    out = run([sys.executable, os.environ["FRAME_COST"], "--database", database, "--camera", CAMERA, "--frames",
               frames, "--build", os.environ["BUILD"]] + list(options))
    rows = {}
    for line in out.splitlines():
        m = re.match(r"^(\s*\S.*?)\s{2,}(-?[\d,]+)(\s+-?[\d.]+%)?$", line)
        if m:
            rows[m.group(1).strip()] = int(m.group(2).replace(",", ""))
    return out, rows


def check_nesting(rows):
    # Disjoint calls of MultiPipeline::Process (the outline descriptors are not: two of
    # them run inside the projections).
    inner = ["segment", "skeleton: joint model", "skeleton: morphological", "projections", "features", "matching",
             "tracking", "pose"]
    assert rows["segment"] > 0 and rows["outline descriptors"] > 0 and rows["pose"] > 0, rows
    assert rows["outline descriptors"] < rows["projections"] + rows["segment"], rows
    assert sum(rows[k] for k in inner) <= rows["pipeline"] <= rows["frame on the pipeline thread"], rows
    # Each row is rounded to an instruction on its own.
    assert abs(rows["daemon per frame"] - rows["frame on the pipeline thread"] - rows["capture hand-over"]) <= 1, rows
    # depthcapd's own code is most of the daemon's frame, which also runs libc's and
    # the libraries'; the program's total (less the .oni player, whose waits follow
    # the clock) holds the whole pipeline thread, to within the other threads' few
    # thousand instructions more or less over 2 frames (the capture thread's reading
    # ahead, the main thread's clock-driven work).
    assert 0 < rows["depthcapd's own functions"] < rows["daemon per frame"], rows
    assert rows["whole process, less the .oni player"] >= 0.99 * rows["frame on the pipeline thread"], rows


def case_live_skeletons(work):
    """Morphological without a model, the joint model's with one; repeatable figures."""
    if shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None:
        raise case_script.Skip("valgrind is not installed (tools/deps installs it)")
    plain = os.path.join(work, "plain.db")
    run(DEPTHCAP + ["db", "enroll", plain, "--synthetic", "squat"])
    out, rows = frame_cost(plain)
    check_nesting(rows)
    assert rows["skeleton: morphological"] > 0 and rows["skeleton: joint model"] == 0, out
    # Again, on a new recording of the same frames: the pipeline thread within 0.1%
    # (the allocator's paths differ by a few instructions between runs of threads).
    # The capture thread may read one frame ahead before the daemon stops, which
    # over 2 frames is half a frame's reading more, and a frame's hand-over is a few
    # thousand instructions: its row can come out at or below 0. Only that it is
    # there and small beside the pipeline's is checked.
    again_out, again = frame_cost(plain)
    for label in ("frame on the pipeline thread", "pipeline", "segment", "skeleton: morphological", "pose"):
        assert abs(again[label] - rows[label]) <= rows[label] // 1000, "two runs differ:\n%s\n%s" % (out, again_out)
    for table in (rows, again):
        assert abs(table["capture hand-over"]) < table["frame on the pipeline thread"] // 10, again_out
    model = os.path.join(work, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(30))
    learned = os.path.join(work, "learned.db")
    run(DEPTHCAP + ["db", "create", learned, "--joint-model", model])
    run(DEPTHCAP + ["db", "enroll", learned, "--synthetic", "squat"])
    out, rows = frame_cost(learned)
    check_nesting(rows)
    assert rows["skeleton: joint model"] > 0 and rows["skeleton: morphological"] == 0, out


def case_arm64(work):
    """The arm64 build's whole process per frame, its functions adding up to it."""
    if shutil.which("qemu-aarch64") is None:
        raise case_script.Skip("qemu-aarch64 is not installed (tools/deps --arm64 installs qemu-user)")
    plain = os.path.join(work, "plain.db")
    run(DEPTHCAP + ["db", "enroll", plain, "--synthetic", "squat"])
    out, rows = frame_cost(plain, "2,6", ["--arm64"])
    assert "(arm64, under qemu-aarch64)" in out, out
    whole = rows.pop("whole process, less the .oni player")
    own = rows.pop("depthcapd's own functions")
    rows.pop("OpenNI2's .oni player (replays the camera)")  # its waits follow the clock: any value
    outside = rows["outside depthcapd (libc, the libraries, OpenNI2)"]
    assert whole > 0 and 0 < own < whole, out
    # The rows are each rounded on their own: within one instruction a row.
    assert abs(sum(rows.values()) - whole) <= len(rows), out
    assert abs(own + outside - whole) <= 2, out
    # Without a joint model the live skeleton is the morphological one, which costs
    # the most of depthcapd's own functions (lib/skeleton's internals).
    assert any(name.startswith("depthcap::skeleton_internal::") for name in rows), out
    assert not any(name.startswith("depthcap::forest::") for name in rows), out
    # Again on a new recording: depthcapd's own instructions within 1% (what runs
    # outside it includes the threads' waits, which follow the emulator's time).
    again_out, again = frame_cost(plain, "2,6", ["--arm64"])
    assert abs(again["depthcapd's own functions"] - own) <= own // 100, "two runs differ:\n%s\n%s" % (out, again_out)


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(case_script.run_in_temp_dir(CASES, "depthcap-frame-cost-"))
