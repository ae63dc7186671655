#!/usr/bin/env python3
"""tools/frame-cost end to end: depthcapd under callgrind on the virtual camera.

  frame_cost_test.py CASE     (exit 0 pass, 1 fail, 77 skipped: no valgrind)

Needs DEPTHCAP (the depthcap command), BUILD (the build tree whose depthcap and
depthcapd the script runs) and FRAME_COST (the script).
A database of the synthetic squat, without and with a joint model (written from its
byte format, tests/support/joint_model_file.py): the table names the live skeleton
that ran, its stages are nested as the data path nests them, and two runs agree.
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


def frame_cost(database):
    out = run([sys.executable, os.environ["FRAME_COST"], "--database", database, "--camera", CAMERA, "--frames",
               "2,4", "--build", os.environ["BUILD"]])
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


def case_live_skeletons(work):
    """Morphological without a model, the joint model's with one; repeatable figures."""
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


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    missing = shutil.which("valgrind") is None or shutil.which("callgrind_annotate") is None
    sys.exit(case_script.run_in_temp_dir(CASES, "depthcap-frame-cost-",
                                         "valgrind is not installed (tools/deps installs it)" if missing else None))
