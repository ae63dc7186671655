#!/usr/bin/env python3
"""depthcap eval-multi on one pair of real MSR Action3D people side by side at different
depths, a few frames, against a small database of three subject-1 sequences: the table
has both people, the room's camera stands 0.6-2 m above its floor, both are found
together in most frames, every MPJPE is finite and positive, the composite costs at
most 10% of MPJPE against each person alone, and there is no id switch (the people
stand 0.9 m apart in depth and 1.1 m sideways); the same with the empty room learned
first (--room-frames), and then no false person at all.

  eval_multi_test.py      (exit 0 pass, 1 fail, 77 skipped with the reason)

Needs DEPTHCAP (the executable, possibly behind an emulator) and DEPTHCAP_SHARED_DATA
(the folder holding msr-action3d/) in the environment.
"""
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile

DEPTHCAP = shlex.split(os.environ["DEPTHCAP"])
DATA = os.path.join(os.environ.get("DEPTHCAP_SHARED_DATA", ""), "msr-action3d")
DATABASE_SEQUENCES = ["a01_s01_e01", "a07_s01_e01", "a15_s01_e01"]
FRAMES = 20


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args):
    r = subprocess.run(DEPTHCAP + args, capture_output=True, text=True, timeout=300, stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout, r.stderr


def enroll(db):
    for name in DATABASE_SEQUENCES:
        mat = os.path.join(DATA, "depth", name + "_sdepth.mat")
        skeleton = os.path.join(DATA, "skeleton", name + "_skeleton3D.txt")
        rc, out, err = run(["db", "enroll", "--mat", mat, "--skeleton-file", skeleton, db])
        if rc != 0:
            fail("db enroll %s: rc %d: %s%s" % (name, rc, out, err))


def main():
    if not os.path.isdir(os.path.join(DATA, "depth")):
        print("SKIP: no MSR Action3D data at %s (../shared/data is absent)" % DATA)
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "small.db")
        enroll(db)
        args = ["eval-multi", "--data", DATA, "--pairs", "1", "--frames", str(FRAMES), "--seed", "1", "--database", db]
        rc, out, err = run(args)
        if rc == 0:
            check_pair(out)
            without = false_people(out)
            rc, out, err = run(args + ["--room-frames", "5"])
    if rc != 0:
        fail("eval-multi: rc %d: %s%s" % (rc, out, err))
    check_pair(out)
    # This pair's room holds a box taken for a person in most frames; with the empty
    # room learned first, nothing of the room is ever a person.
    if without[1] == 0:
        fail("no false people without the room learned: the scene tests nothing")
    if false_people(out) != (0, 0):
        fail("false people with the room learned: %s alone, %s together" % false_people(out))
    print("ok: eval-multi on one pair, with and without the room learned")
    return 0


def false_people(out):
    """False people per frame (alone, together) from the summary line."""
    m = re.search(r"false people per frame ([0-9.]+) alone \(both runs\), ([0-9.]+) together", out)
    if not m:
        fail("no false people in the summary")
    return float(m.group(1)), float(m.group(2))


def check_pair(out):
    print(out)
    rows = [line.split() for line in out.splitlines() if re.match(r"^1 +a\d\d_s0[2468]_e0\d ", line)]
    if len(rows) != 2:
        fail("expected two people of pair 1 in the table")
    # The camera stands where a Kinect on a stand would, above the floor the nearer
    # person stands on (its height, m, ends the pair's first row).
    camera_m = float(rows[0][-1])
    if not 0.6 <= camera_m <= 2.0:
        fail("the room's camera stands %.2f m above its floor" % camera_m)
    subjects = {r[1][4:7] for r in rows}
    if len(subjects) != 2:
        fail("the two people are one subject: %s" % subjects)
    for r in rows:
        if int(r[3]) != FRAMES:
            fail("%s: %s frames, expected %d" % (r[1], r[3], FRAMES))
        alone, both, ratio = float(r[4]), float(r[5]), float(r[6])
        if not (math.isfinite(alone) and math.isfinite(both) and alone > 0 and both > 0):
            fail("%s: MPJPE alone %s together %s" % (r[1], r[4], r[5]))
        if ratio > 1.10:
            fail("%s: MPJPE together / alone = %.3f > 1.10" % (r[1], ratio))
    summary = re.search(r"both found in ([0-9.]+)% of \d+ frames with both truths; id switches (\d+);", out)
    if not summary:
        fail("no summary line")
    if float(summary.group(1)) < 80:
        fail("both people found in only %s%% of frames" % summary.group(1))
    if int(summary.group(2)) != 0:
        fail("%s id switches on two people far apart" % summary.group(2))


if __name__ == "__main__":
    sys.exit(main())
