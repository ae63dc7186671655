#!/usr/bin/env python3
"""`depthcap record` stopped by SIGINT (Ctrl-C) or SIGTERM in the middle of a
recording of the virtual camera: the command exits non-zero (128 + the signal) saying
it was interrupted, no temporary file is left in the folder, and an existing output
file is byte for byte as it was (or, when there was none, none is made).

  record_interrupt_test.py CASE     CASE: sigint_keep | sigterm_new
                                    (exit 0 pass, 1 fail, 77 skipped with the reason)

Environment: DEPTHCAP (the executable); DEPTHCAP_UNDER_EMULATOR=1 in a cross build
(skipped: the signal must reach depthcap itself, not an emulator in front of it).
Every wait is bounded (TIMEOUT seconds).
"""
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
import case_script  # noqa: E402

DEPTHCAP = os.environ["DEPTHCAP"]
UNDER_EMULATOR = os.environ.get("DEPTHCAP_UNDER_EMULATOR") == "1"
# 10 fps and far more frames than the test waits for: the signal always comes mid-recording.
URI = "depthcap-virtual://synthetic?motion=squat&distance=3000&fps=10"
FRAMES = 100000
TIMEOUT = 60  # seconds: the longest any one wait may take
POLL = 0.02


def fail(msg):
    raise AssertionError(msg)


def wait_until_recording(proc, temp):
    """Returns once `temp` exists and has grown past its first observed size (the
    header, then frames); fails if depthcap exits first or TIMEOUT passes."""
    first = None
    deadline = time.monotonic() + TIMEOUT
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            out, err = proc.communicate()
            fail("depthcap record ended (%d) before it was interrupted: %s%s" % (proc.returncode, out, err))
        if os.path.exists(temp):
            size = os.path.getsize(temp)
            if first is None:
                first = size
            elif size > first:
                return
        time.sleep(POLL)
    fail("no growing temporary file %s within %d s" % (temp, TIMEOUT))


def interrupt(folder, output, sig):
    """Records into `output`, sends `sig` mid-recording; returns (status, stderr)."""
    proc = subprocess.Popen([DEPTHCAP, "record", URI, output, "--frames", str(FRAMES)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, stdin=subprocess.DEVNULL, text=True)
    try:
        wait_until_recording(proc, "%s.tmp-%d.oni" % (output, proc.pid))
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        fail("depthcap record did not stop within %d s of the signal" % TIMEOUT)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc.returncode, err


def check(folder, output, sig, before):
    status, err = interrupt(folder, output, sig)
    name = "SIGINT" if sig == signal.SIGINT else "SIGTERM"
    if status != 128 + sig:
        fail("exit status %d after %s, expected %d; stderr: %s" % (status, name, 128 + sig, err))
    expected = "interrupted (%s); %s %s" % (name, output, "left as it was" if before is not None else "not written")
    if expected not in err:
        fail("stderr does not say '%s':\n%s" % (expected, err))
    left = sorted(os.listdir(folder))
    wanted = [os.path.basename(output)] if before is not None else []
    if left != wanted:
        fail("the folder holds %s after %s, expected %s" % (left, name, wanted))
    if before is not None:
        with open(output, "rb") as f:
            if f.read() != before:
                fail("%s changed although the recording was interrupted" % output)


def case_sigint_keep(folder):
    output = os.path.join(folder, "KEEP.oni")
    before = bytes(range(256)) * 64  # any content: it must stay byte for byte
    with open(output, "wb") as f:
        f.write(before)
    check(folder, output, signal.SIGINT, before)


def case_sigterm_new(folder):
    check(folder, os.path.join(folder, "new.oni"), signal.SIGTERM, None)


CASES = {"sigint_keep": case_sigint_keep, "sigterm_new": case_sigterm_new}


def main():
    skip_all = None
    if UNDER_EMULATOR:
        skip_all = "the signal must reach depthcap itself, not the emulator in front of it; runs natively"
    return case_script.run_in_temp_dir(CASES, "depthcap-record-interrupt-", skip_all)


if __name__ == "__main__":
    sys.exit(main())
