#!/usr/bin/env python3
"""The Kinect v1 driver end to end: the depthcap CLI and depthcapd on fakenect dumps of
the synthetic performer (written by `depthcap render --fakenect`), with OSC receivers we
did not write (oscdump, python-osc) on 127.0.0.1 only.

  kinect_e2e_test.py CASE    (exit 0 pass, 1 fail, 77 skipped with the reason)

Environment: DEPTHCAP, DEPTHCAPD (the executables), DEPTHCAP_FAKENECT_DIR (the folder of
fakenect's libfreenect.so.0.5), DEPTHCAP_UNDER_EMULATOR=1 in a cross build (every case
skips: they start the executables directly). The helpers and receivers are
tests/app/depthcapd/e2e_test.py's.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "app", "depthcapd"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
import case_script  # noqa: E402
import e2e_test as e2e  # noqa: E402

DEPTHCAP = os.environ["DEPTHCAP"]
DEPTHCAPD = os.environ["DEPTHCAPD"]
FAKENECT_DIR = os.environ["DEPTHCAP_FAKENECT_DIR"]
URI = "freenect://0"
FRAMES = 45  # the daemon case's dump: 1.5 s at 30 fps
fail = e2e.fail


def fakenect_env(dump):
    """The environment that makes the driver load fakenect and play `dump` (None: unset)."""
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = FAKENECT_DIR + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    env.pop("FAKENECT_PATH", None)
    if dump is not None:
        env["FAKENECT_PATH"] = dump
    return env


def run(argv, env=None, expect=0):
    r = subprocess.run(argv, capture_output=True, text=True, timeout=300, env=env)
    if expect is not None and r.returncode != expect:
        fail("%s: exit %d, expected %d: %s%s" % (" ".join(argv), r.returncode, expect, r.stdout, r.stderr))
    return r


class Workspace:
    def __init__(self):
        if not os.path.isdir(FAKENECT_DIR):
            raise case_script.Skip("no fakenect in %s (libfreenect0.5)" % FAKENECT_DIR)
        self.dir = tempfile.mkdtemp(prefix="depthcap-kinect-e2e-")

    def dump(self, name, frames, fps=30, motion="squat"):
        path = os.path.join(self.dir, name)
        r = run([DEPTHCAP, "render", "--motion", motion, "--fakenect", path, "--frames", str(frames),
                 "--fps", str(fps)])
        if "(fakenect dump)" not in r.stdout:
            fail("render --fakenect says: " + r.stdout)
        with open(os.path.join(path, "INDEX.txt")) as f:
            lines = f.read().splitlines()
        if len(lines) != frames or not all(l.startswith("d-") and l.endswith(".pgm") for l in lines):
            fail("INDEX.txt of %d frames holds %d lines: %s" % (frames, len(lines), lines[:3]))
        with open(os.path.join(path, "skeleton.txt")) as f:
            joints = f.read().splitlines()
        if len(joints) != frames * len(e2e.JOINTS):
            fail("skeleton.txt: %d lines for %d frames" % (len(joints), frames))
        return path

    def cleanup(self):
        shutil.rmtree(self.dir, ignore_errors=True)


def case_devices(ws):
    """`depthcap devices` lists the driver and, under fakenect with a dump, the Kinect."""
    dump = ws.dump("devices", 5)
    out = run([DEPTHCAP, "devices"], env=fakenect_env(dump)).stdout
    for needle in ["libDepthcapKinect.so.0", "uri: " + URI, "Kinect v1 (fakenect replay)", "Microsoft", "045e:02ae"]:
        if needle not in out:
            fail("depthcap devices under fakenect lacks %r:\n%s" % (needle, out))
    # fakenect without a dump: no device, a reason, and no exit(1) from fakenect.
    r = run([DEPTHCAP, "devices"], env=fakenect_env(None))
    if URI in r.stdout or "FAKENECT_PATH is not set" not in r.stderr:
        fail("fakenect without FAKENECT_PATH:\n%s%s" % (r.stdout, r.stderr))
    # The real libfreenect and no Kinect: the driver is there, with no device.
    r = run([DEPTHCAP, "devices"])
    if "libDepthcapKinect.so.0" not in r.stdout or URI in r.stdout:
        fail("no Kinect attached:\n%s%s" % (r.stdout, r.stderr))


def case_record(ws):
    """`depthcap record freenect://0` writes every frame it was asked for into a real .oni."""
    dump = ws.dump("record", 24, fps=10)
    oni = os.path.join(ws.dir, "kinect.oni")
    r = run([DEPTHCAP, "record", URI, oni, "--frames", "15"], env=fakenect_env(dump))
    if "15 frames 640x480 at 30 fps" not in r.stdout:
        fail("depthcap record says: " + r.stdout)
    r = run([DEPTHCAP, "inspect", oni, "--frame", "3", "--png", os.path.join(ws.dir, "frame3.png")])
    if not os.path.getsize(os.path.join(ws.dir, "frame3.png")):
        fail("inspect wrote no picture: " + r.stdout)


def case_daemon(ws):
    """depthcapd on the replayed Kinect: joints to oscdump and python-osc; the dump's end is
    a camera loss it survives (logged, reported to the receivers, reopened)."""
    dump = ws.dump("daemon", FRAMES)
    db = os.path.join(ws.dir, "motions.db")
    run([DEPTHCAP, "db", "enroll", db, "--synthetic", "squat,high_wave"])
    dumper, raw = e2e.Oscdump(), e2e.RawReceiver()
    log_path = os.path.join(ws.dir, "depthcapd.log")
    log = open(log_path, "w")
    argv = [DEPTHCAPD, "--camera", URI, "--database", db, "--runtime-dir", os.path.join(ws.dir, "run"),
            "--target", "depthcap@127.0.0.1:%d" % dumper.port, "--target", "depthcap@127.0.0.1:%d" % raw.port]
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=log, text=True, env=fakenect_env(dump))

    def text():
        if not log.closed:
            log.flush()
        with open(log_path) as f:
            return f.read()
    try:
        e2e.wait_for(lambda: "camera lost" in text(), "the loss at the end of the dump")
        e2e.wait_for(lambda: "camera back" in text(), "the reconnect path to reopen freenect://0")
        raw.drain(quiet_s=0.3, limit_s=3)
        if proc.poll() is not None:
            fail("depthcapd ended after the loss (exit %s):\n%s" % (proc.returncode, text()))
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=15)
        if proc.returncode != 0:
            fail("SIGTERM: exit %d:\n%s" % (proc.returncode, text()))
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
        log.close()
    if "camera open: " + URI not in text():
        fail("the log does not name the camera:\n" + text())
    for name, frames in [("oscdump", e2e.frame_bundles("depthcap", e2e.Oscdump.bundles(dumper.stop()))),
                         ("python-osc", e2e.frame_bundles("depthcap", e2e.python_osc_messages(raw.datagrams)))]:
        full = [(n, j) for n, j in frames if sorted(j) == sorted(e2e.JOINTS)]
        if len(full) < 5:  # the live pipeline keeps only the newest frame: a busy machine drops some
            fail("%s: %d frames with all 15 joints of %d played" % (name, len(full), FRAMES))
        numbers = [n for n, _ in frames]
        if numbers != sorted(numbers):
            fail("%s: frames out of order: %s" % (name, numbers))
        torso = sorted(j["torso"][2] for _, j in full)
        if not 1.8 < torso[len(torso) // 2] < 3.2:  # the performer stands 2.5 m away
            fail("%s: the torso's median depth is %.2f m" % (name, torso[len(torso) // 2]))
        print("%s: %d frames with 15 joints, torso median depth %.3f m" % (name, len(full), torso[len(torso) // 2]))
    if b"reconnecting" not in b"".join(raw.datagrams):
        fail("no status with 'reconnecting' reached the receiver")


def case_missing_dump(ws):
    """A missing dump: `depthcap record` fails naming it; depthcapd logs it and keeps retrying."""
    missing = os.path.join(ws.dir, "no-such-dump")
    r = run([DEPTHCAP, "record", URI, os.path.join(ws.dir, "x.oni"), "--frames", "5"],
            env=fakenect_env(missing), expect=1)
    if missing not in r.stderr or "Cannot open file" in r.stdout:
        fail("record on a missing dump: %s%s" % (r.stdout, r.stderr))
    db = os.path.join(ws.dir, "motions.db")
    run([DEPTHCAP, "db", "enroll", db, "--synthetic", "squat"])
    log_path = os.path.join(ws.dir, "depthcapd.log")
    with open(log_path, "w") as log:
        proc = subprocess.Popen([DEPTHCAPD, "--camera", URI, "--database", db, "--runtime-dir",
                                 os.path.join(ws.dir, "run")], stdout=subprocess.DEVNULL, stderr=log,
                                env=fakenect_env(missing))
        try:
            e2e.wait_for(lambda: "retrying" in open(log_path).read(), "the failed open in the log")
            time.sleep(3)  # several reopen attempts (1 s apart at first)
            if proc.poll() is not None:
                fail("depthcapd ended (exit %s)" % proc.returncode)
            if missing not in open(log_path).read():
                fail("the log does not name the dump:\n" + open(log_path).read())
            proc.send_signal(signal.SIGTERM)
            proc.wait(timeout=15)
            if proc.returncode != 0:
                fail("SIGTERM: exit %d" % proc.returncode)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()


CASES = {"devices": case_devices, "record": case_record, "daemon": case_daemon, "missing_dump": case_missing_dump}


def workspace_for(name):
    """The workspace case `name` runs in; python-osc made sure of first for the daemon
    case (that may re-run this script, so before any input is made)."""
    if name == "daemon":
        e2e.require_python_osc()
    return Workspace()


def main():
    name = case_script.chosen_case(CASES)
    if name is None:
        return 2
    if os.environ.get("DEPTHCAP_UNDER_EMULATOR") == "1":
        print("SKIPPED: the Kinect end-to-end tests start depthcap and depthcapd directly; they run natively")
        return 77
    return case_script.run_case(CASES[name], lambda: workspace_for(name))


if __name__ == "__main__":
    sys.exit(main())
