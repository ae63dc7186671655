#!/usr/bin/env python3
"""tools/make-load-db: copies a small database's motions into a large one that
`depthcap db verify` accepts, with the same identity on every run, and refuses an
existing output and a missing source, naming them. --joint-model stores the model file
in the output byte for byte; a missing model file and --frames below 1 are refused
with one line (no traceback), and no output is made.

Environment: DEPTHCAP (the depthcap executable), MAKE_LOAD_DB (the script)."""
import hashlib
import os
import re
import sqlite3
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from joint_model_file import tiny_joint_model  # noqa: E402


def run(argv):
    return subprocess.run(argv, capture_output=True, text=True, timeout=300)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def info(depthcap, db):
    p = run([depthcap, "db", "info", db])
    if p.returncode != 0:
        fail("db info %s: %s" % (db, p.stderr))
    fields = dict(re.findall(r"^(\w+): (.*)$", p.stdout, re.M))
    return fields


def main():
    depthcap, tool = os.environ["DEPTHCAP"], os.environ["MAKE_LOAD_DB"]
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "src.db")
        p = run([depthcap, "db", "enroll", src, "--synthetic", "squat,punch"])
        if p.returncode != 0:
            fail("enroll: " + p.stderr)
        src_frames = int(info(depthcap, src)["frames"])
        wanted = 3 * src_frames + 1  # four copies of the first motion at least
        outs = []
        for k in range(2):
            out = os.path.join(tmp, "out%d.db" % k)
            p = run([sys.executable, tool, src, out, "--frames", str(wanted), "--depthcap", depthcap])
            if p.returncode != 0:
                fail("make-load-db: " + p.stdout + p.stderr)
            outs.append(info(depthcap, out))
            v = run([depthcap, "db", "verify", out])
            if v.returncode != 0:
                fail("db verify %s: %s" % (out, v.stdout + v.stderr))
        frames, motions = int(outs[0]["frames"]), int(outs[0]["motions"])
        if not wanted <= frames < wanted + src_frames:
            fail("%d frames for --frames %d (source %d)" % (frames, wanted, src_frames))
        if motions < 7:
            fail("%d motions: the two source motions were not copied 3.5 times" % motions)
        if outs[0]["identity"] != outs[1]["identity"]:
            fail("identities differ between runs: %s, %s" % (outs[0]["identity"], outs[1]["identity"]))
        again = run([sys.executable, tool, src, os.path.join(tmp, "out0.db"), "--depthcap", depthcap])
        if again.returncode == 0 or "out0.db exists" not in again.stderr:
            fail("an existing output was not refused by name: %d %s" % (again.returncode, again.stderr))
        missing = run([sys.executable, tool, os.path.join(tmp, "none.db"), os.path.join(tmp, "x.db"),
                       "--depthcap", depthcap])
        if missing.returncode == 0 or "none.db" not in missing.stderr:
            fail("a missing source was not refused by name: %d %s" % (missing.returncode, missing.stderr))
        check_refusals(depthcap, tool, tmp, src)
        check_joint_model(depthcap, tool, tmp, src, wanted)
        print("make-load-db: %d frames, %d motions from %d, identity %s twice" % (frames, motions, src_frames,
                                                                                outs[0]["identity"]))


def refused(p, code, words, out):
    """p exited `code` with one line on stderr holding every word (after the usage, for
    a usage error), no traceback, and made no `out`."""
    lines = p.stderr.strip().splitlines()
    if p.returncode != code or "Traceback" in p.stderr or not lines or (code != 2 and len(lines) != 1):
        fail("expected exit %d and one line, got %d: %s" % (code, p.returncode, p.stderr))
    for w in words:
        if w not in lines[-1]:
            fail("'%s' not in: %s" % (w, p.stderr))
    if os.path.exists(out):
        fail("%s was made by a refused run" % out)


def check_refusals(depthcap, tool, tmp, src):
    out = os.path.join(tmp, "refused.db")
    for frames in ("0", "-5"):
        p = run([sys.executable, tool, src, out, "--frames", frames, "--depthcap", depthcap])
        refused(p, 2, ["--frames " + frames], out)
    missing = os.path.join(tmp, "nonexist.model")
    p = run([sys.executable, tool, src, out, "--joint-model", missing, "--depthcap", depthcap])
    refused(p, 1, [missing, "No such file"], out)
    bad = os.path.join(tmp, "bad.model")
    with open(bad, "wb") as f:
        f.write(b"not a model\n")
    p = run([sys.executable, tool, src, out, "--joint-model", bad, "--depthcap", depthcap])
    refused(p, 1, ["bad.model", "not a joint model"], out)


def check_joint_model(depthcap, tool, tmp, src, wanted):
    """--joint-model with a valid model: an OUT that verifies, holding the model's bytes."""
    model = os.path.join(tmp, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(25))
    out = os.path.join(tmp, "learned.db")
    p = run([sys.executable, tool, src, out, "--frames", str(wanted), "--joint-model", model, "--depthcap", depthcap])
    if p.returncode != 0:
        fail("make-load-db --joint-model: " + p.stdout + p.stderr)
    v = run([depthcap, "db", "verify", out])
    if v.returncode != 0:
        fail("db verify %s: %s" % (out, v.stdout + v.stderr))
    if int(info(depthcap, out)["frames"]) < wanted:
        fail("fewer than %d frames with --joint-model" % wanted)
    con = sqlite3.connect("file:%s?mode=ro" % out, uri=True)
    try:
        sha, blob = con.execute("SELECT sha256, bytes FROM joint_model").fetchone()
    finally:
        con.close()
    with open(model, "rb") as f:
        if bytes(blob) != f.read() or sha != hashlib.sha256(bytes(blob)).hexdigest():
            fail("the stored joint model is not the model file")
    again = os.path.join(tmp, "twice.db")
    p = run([sys.executable, tool, out, again, "--joint-model", model, "--depthcap", depthcap])
    refused(p, 1, ["learned.db", "already has a joint model"], again)


if __name__ == "__main__":
    main()
