#!/usr/bin/env python3
"""depthcap render --people N writes every person's exact joints: DIR/truth.csv has
the header, N persons with 15 joints each on every frame, a visible pixel count per
person that is the same on each of its rows, person 0's joints equal to
DIR/skeleton.txt, and the depth frames beside it; a count outside 1..4 and a scene
that needs more people are refused (exit 2).

  render_truth_test.py      (exit 0 pass, 1 fail)

Needs DEPTHCAP (the executable, possibly behind an emulator) in the environment.
"""
import csv
import os
import shlex
import subprocess
import sys
import tempfile

DEPTHCAP = shlex.split(os.environ["DEPTHCAP"])
FRAMES = 3
HEADER = ["frame", "person", "joint", "x_mm", "y_mm", "z_mm", "visible_px"]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args):
    r = subprocess.run(DEPTHCAP + args, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout + r.stderr


def check_truth(folder, people):
    with open(os.path.join(folder, "truth.csv"), newline="") as f:
        rows = list(csv.reader(f))
    if rows[0] != HEADER:
        fail("truth.csv header %s" % rows[0])
    rows = rows[1:]
    if len(rows) != FRAMES * people * 15:
        fail("truth.csv: %d rows for %d frames of %d people" % (len(rows), FRAMES, people))
    for frame in range(FRAMES):
        mine = [r for r in rows if int(r[0]) == frame]
        persons = sorted({int(r[1]) for r in mine})
        if persons != list(range(people)):
            fail("frame %d: persons %s" % (frame, persons))
        for p in persons:
            joints = [r for r in mine if int(r[1]) == p]
            if len(joints) != 15 or len({r[2] for r in joints}) != 15:
                fail("frame %d person %d: %d joint rows" % (frame, p, len(joints)))
            if len({r[6] for r in joints}) != 1:
                fail("frame %d person %d: visible_px differs between rows" % (frame, p))
            if not all(float(r[5]) > 1000 for r in joints):
                fail("frame %d person %d: a joint nearer than 1 m" % (frame, p))
    # The people are not all in one place.
    torsos = {(r[0], r[1]): float(r[3]) for r in rows if r[2] == "torso"}
    if people > 1 and abs(torsos[("0", "0")] - torsos[("0", "1")]) < 300:
        fail("persons 0 and 1 stand in the same place")
    with open(os.path.join(folder, "skeleton.txt")) as f:
        skeleton = [line.split() for line in f]
    first = [[r[0], r[2], r[3], r[4], r[5]] for r in rows if r[1] == "0"]
    if skeleton != first:
        fail("skeleton.txt is not person 0 of truth.csv")
    frames = sorted(n for n in os.listdir(folder) if n.startswith("frame-"))
    if len(frames) != FRAMES or os.path.getsize(os.path.join(folder, frames[0])) != 320 * 240 * 2:
        fail("frames: %s" % frames)


def main():
    with tempfile.TemporaryDirectory() as tmp:
        for people, scene in ((2, "passing"), (1, "")):
            folder = os.path.join(tmp, "p%d" % people)
            args = ["render", "--motion", "idle", "--out", folder, "--frames", str(FRAMES), "--people", str(people)]
            rc, out = run(args + (["--scene", scene] if scene else []))
            if rc != 0:
                fail("render --people %d: exit %d: %s" % (people, rc, out))
            check_truth(folder, people)
        for args, expected in ((["--people", "5"], "--people must be 1..4"),
                               (["--scene", "crossing"], "needs at least 2 people")):
            rc, out = run(["render", "--motion", "idle", "--out", os.path.join(tmp, "bad")] + args)
            if rc != 2 or expected not in out:
                fail("render %s: exit %d: %s" % (" ".join(args), rc, out))
    print("ok")


if __name__ == "__main__":
    main()
