#!/usr/bin/env python3
"""End to end: osc_fixture_sender's sequence (tests/support/osc_fixture.h) through receivers we
did not write, and through tools/depthcap-watch. One case per run:

    receivers_test.py oscdump_depthcap|oscdump_osceleton|oscdump_touchdesigner
    receivers_test.py pythonosc_depthcap|pythonosc_osceleton|pythonosc_touchdesigner
    receivers_test.py watch_once|watch_count|watch_timeout|watch_wrong_profile
    receivers_test.py pd_depthcap       (docs/examples/depthcap-receive.pd in Pure Data)

Environment: OSC_FIXTURE_SENDER (the sender's command, with the emulator in a cross
build), DEPTHCAP_WATCH (tools/depthcap-watch), DEPTHCAP_TEST_PYTHON (the test
virtualenv's python, which has python-osc). Exit 0 passed, 1 failed, 77 skipped (a
receiver is missing; the reason is printed). Loopback only; every wait is bounded.
"""
import os
import shlex
import shutil
import socket
import subprocess
import sys
import tempfile
import time

FRAMES = 20
WAIT_S = 15  # the longest any step may take (the sender runs under qemu in a cross build)
JOINTS = ["head", "neck", "torso", "l_shoulder", "l_elbow", "l_hand", "r_shoulder", "r_elbow",
          "r_hand", "l_hip", "l_knee", "l_foot", "r_hip", "r_knee", "r_foot"]
TD_JOINTS = ["head", "neck", "torso", "shoulder_l", "elbow_l", "hand_l", "shoulder_r", "elbow_r",
             "hand_r", "hip_l", "knee_l", "foot_l", "hip_r", "knee_r", "foot_r"]
UNITS = {"depthcap": "m", "osceleton": "normalised", "touchdesigner": "m"}


def skip(why):
    print("SKIPPED: " + why)
    sys.exit(77)


def fail(why):
    print("FAILED: " + why)
    sys.exit(1)


# --- The fixture, as tests/support/osc_fixture.h defines it -----------------------------------

def fixture(k, n):
    joints = []
    for j, name in enumerate(JOINTS):
        joints.append((j, 100 * j - 700 + k, 1000 - 50 * j, 2500 + 10 * k, 0.25 if (j + k) % 5 == 0 else 1.0))
    us = 5000000 + 33333 * k
    f = {"frame": 1000 + k, "sec": us // 1000000, "usec": us % 1000000, "us": us, "joints": joints,
         "matched": k >= 3}
    if f["matched"]:
        f.update(name="fixture_motion_%d" % (k % 3), action="high arm wave", progress=k / (n - 1), cost=0.5,
                 confidence=0.75)
    else:
        f.update(name="", action="", progress=0.0, cost=0.0, confidence=0.0)
    return f


def convert(x, y, z, units):
    if units == "m":
        return x / 1000.0, y / 1000.0, z / 1000.0
    if units == "mm":
        return float(x), float(y), float(z)
    # OSCeleton's picture: x from the image's left (0) to its right (1), +X towards 1.
    return (1280.0 + x) / 2560.0, (960.0 - y) / 1920.0, z * 7.8125 / 10000.0


def expected(profile, n=FRAMES):
    """(frame or None, address, args) in the order sent, without the per-datagram headers."""
    units = UNITS[profile]
    out = []
    # fps, camera, database, frames, dropped frames, uptime, send errors, users, dropped detections
    status_depthcap = [(None, "/depthcap/status", [30.0, "streaming", "fixture.db", n, 0, 1.5, 0, 1, 0])]
    if profile == "depthcap":
        out.append((None, "/depthcap/user/enter", [1]))
        for k in range(n):
            f = fixture(k, n)
            out.append((f["frame"], "/depthcap/user/1/motion",
                        [1 if f["matched"] else 0, f["name"], f["action"], f["progress"], f["cost"], f["confidence"]]))
            for j, x, y, z, c in f["joints"]:
                out.append((f["frame"], "/depthcap/user/1/joint/" + JOINTS[j], list(convert(x, y, z, units)) + [c]))
        out += status_depthcap
        out.append((None, "/depthcap/user/leave", [1]))
    elif profile == "osceleton":
        out += [(None, "/new_user", [1]), (None, "/new_skel", [1])]
        for k in range(n):
            f = fixture(k, n)
            for j, x, y, z, c in f["joints"]:
                if c >= 0.5:
                    out.append((f["frame"], "/joint", [JOINTS[j], 1] + list(convert(x, y, z, units))))
        out += status_depthcap
        out.append((None, "/lost_user", [1]))
    else:
        out.append((None, "/p1/present", [1.0]))
        for k in range(n):
            f = fixture(k, n)
            m = f["matched"]
            out += [(f["frame"], "/p1/present", [1.0]), (f["frame"], "/p1/matched", [1.0 if m else 0.0]),
                    (f["frame"], "/p1/progress", [f["progress"]]), (f["frame"], "/p1/confidence", [f["confidence"]]),
                    (f["frame"], "/p1/cost", [f["cost"]]), (f["frame"], "/p1/motion", [f["name"]]),
                    (f["frame"], "/p1/action", [f["action"]])]
            for j, x, y, z, c in f["joints"]:
                for axis, v in zip((":tx", ":ty", ":tz"), convert(x, y, z, units)):
                    out.append((f["frame"], "/p1/" + TD_JOINTS[j] + axis, [v]))
        out += [(None, "/depthcap/status/fps", [30.0]), (None, "/depthcap/status/streaming", [1.0]),
                (None, "/depthcap/status/frames", [n]), (None, "/depthcap/status/dropped_frames", [0]),
                (None, "/depthcap/status/uptime", [1.5]), (None, "/depthcap/status/camera", ["streaming"]),
                (None, "/depthcap/status/database", ["fixture.db"]), (None, "/depthcap/status/send_errors", [0]),
                (None, "/depthcap/status/users", [1]), (None, "/depthcap/status/dropped_detections", [0])]
        out.append((None, "/p1/present", [0.0]))
    return out


LAST = {"depthcap": "/depthcap/user/leave", "osceleton": "/lost_user", "touchdesigner": "/p1/present"}


def tags_of(args):
    return "".join("s" if isinstance(a, str) else "i" if isinstance(a, int) else "f" for a in args)


def strip_headers(profile, messages):
    """(address, tags, args) as received -> (frame, address, tags, args); checks the headers."""
    frames = {fixture(k, FRAMES)["frame"]: fixture(k, FRAMES) for k in range(FRAMES)}
    out, current = [], None
    for address, tags, args in messages:
        header = None
        if profile == "depthcap" and address == "/depthcap/user/1/frame":
            header = (tags == "iiiii", args[0], args[1:3])
        elif profile == "osceleton" and address == "/depthcap/frame":
            header = (tags == "iiiiii" and args[0] == 1, args[1], args[2:4])
        elif profile == "touchdesigner" and address == "/p1/frame":
            header = (tags == "i", args[0], None)
        elif profile == "touchdesigner" and address == "/p1/time":
            f = frames.get(current)
            if tags != "f" or f is None or abs(args[0] - f["us"] / 1e6) > 1e-3:
                fail("bad /p1/time %s %r for frame %r" % (tags, args, current))
            continue
        if header is not None:
            ok, frame, time_args = header
            if not ok or frame not in frames:
                fail("bad frame header %s %s %r" % (address, tags, args))
            if time_args is not None and list(time_args) != [frames[frame]["sec"], frames[frame]["usec"]]:
                fail("frame %d: capture time %r, expected %r" % (frame, time_args,
                                                                 [frames[frame]["sec"], frames[frame]["usec"]]))
            current = frame
            continue
        # Events and the heartbeat come between frames: not part of one.
        is_frame_part = not (address.startswith("/depthcap/status") or address in (
            "/depthcap/user/enter", "/depthcap/user/leave", "/new_user", "/new_skel", "/lost_user"))
        if profile == "touchdesigner" and address == "/p1/present" and (current is None or args == [0.0]):
            is_frame_part = False
        out.append((current if is_frame_part else None, address, tags, args))
    return out


def compare(profile, received):
    want = expected(profile)
    got = strip_headers(profile, received)
    for i, (w, g) in enumerate(zip(want, got)):
        wframe, waddress, wargs = w
        gframe, gaddress, gtags, gargs = g
        where = "message %d (frame %s)" % (i, wframe)
        if (gframe, gaddress) != (wframe, waddress):
            fail("%s: got %s of frame %s, expected %s of frame %s" % (where, gaddress, gframe, waddress, wframe))
        if gtags != tags_of(wargs):
            fail("%s %s: type tags %s, expected %s" % (where, waddress, gtags, tags_of(wargs)))
        for a, b in zip(gargs, wargs):
            if isinstance(b, float):
                if abs(a - b) > 1e-5 + 1e-6 * abs(b):
                    fail("%s %s: %r, expected %r" % (where, waddress, gargs, wargs))
            elif a != b:
                fail("%s %s: %r, expected %r" % (where, waddress, gargs, wargs))
    if len(got) != len(want):
        fail("%d messages received, %d expected (first missing: %r)" % (
            len(got), len(want), want[len(got)] if len(got) < len(want) else None))
    frames = sorted({f for f, _, _, _ in got if f is not None})
    print("%s: all %d messages of %d frames arrived in order with the expected values" % (
        profile, len(got), len(frames)))


# --- Helpers -------------------------------------------------------------------------

def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def udp_bound(port):
    """Whether a UDP socket is bound to `port` (IPv4, or IPv6 dual-stack as Pd's)."""
    for table in ("/proc/net/udp", "/proc/net/udp6"):
        try:
            with open(table) as f:
                next(f)
                if any(line.split()[1].endswith(":%04X" % port) for line in f):
                    return True
        except OSError:
            pass
    return False


def stop(proc):
    """Terminates `proc` and waits for it; killed if it has not exited within 5 s."""
    proc.terminate()
    try:
        proc.wait(timeout=5)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=5)


def wait_bound(port, proc, what):
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        if udp_bound(port):
            return
        if proc.poll() is not None:
            fail("%s exited (%d) before listening on port %d: %s" % (what, proc.returncode, port,
                                                                     proc.stderr.read() if proc.stderr else ""))
        time.sleep(0.05)
    fail("%s did not listen on port %d within %d s" % (what, port, WAIT_S))


def run_sender(profile, port, frames=FRAMES, receiver_may_quit=False):
    """Sends the fixture; receiver_may_quit: a receiver that exits once it has what it
    wants (depthcap-watch --once) makes the rest "Connection refused", which is fine."""
    cmd = shlex.split(os.environ["OSC_FIXTURE_SENDER"]) + [
        "--port", str(port), "--profile", profile, "--units", UNITS.get(profile, "m"), "--frames", str(frames)]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=WAIT_S * 4)
    errors = [line for line in r.stderr.splitlines() if line.strip()]
    refused_only = errors and all("Connection refused" in line for line in errors)
    if r.returncode != 0 and not (receiver_may_quit and refused_only):
        fail("sender failed (%d): %s%s" % (r.returncode, r.stdout, r.stderr))
    print(r.stdout.strip())


# --- Cases ---------------------------------------------------------------------------

def parse_oscdump_line(line):
    parts = shlex.split(line)
    if len(parts) < 2:
        fail("unreadable oscdump line: %r" % line)
    # "<timetag> <address> <tags> <args>" inside bundles; "<address> <tags> <args>" outside.
    if not parts[0].startswith("/"):
        parts = parts[1:]
    address, tags, raw = parts[0], parts[1] if len(parts) > 1 else "", parts[2:]
    if len(raw) != len(tags):
        fail("oscdump line with %d arguments for type tags %r: %r" % (len(raw), tags, line))
    args = [int(v) if t == "i" else float(v) if t == "f" else v for t, v in zip(tags, raw)]
    return address, tags, args


def case_oscdump(profile):
    oscdump = shutil.which("oscdump")
    if oscdump is None:
        skip("oscdump is not installed (Debian package liblo-tools; tools/deps installs it)")
    port = free_port()
    proc = subprocess.Popen([oscdump, "-L", str(port)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        wait_bound(port, proc, "oscdump")
        run_sender(profile, port)
        lines, deadline = [], time.monotonic() + WAIT_S
        os.set_blocking(proc.stdout.fileno(), False)
        buffered = ""
        import selectors
        sel = selectors.DefaultSelector()
        sel.register(proc.stdout, selectors.EVENT_READ)
        done = False
        while not done and time.monotonic() < deadline:
            if not sel.select(timeout=0.2):
                continue
            chunk = proc.stdout.read()
            if not chunk:
                break
            buffered += chunk
            *complete, buffered = buffered.split("\n")
            for line in complete:
                if line.strip():
                    lines.append(line)
                    done = done or parse_oscdump_line(line)[0] == LAST[profile] and (
                        profile != "touchdesigner" or line.rstrip().endswith(" 0.000000"))
        if not done:
            fail("oscdump printed %d lines, never the final %s within %d s" % (len(lines), LAST[profile], WAIT_S))
    finally:
        stop(proc)
    compare(profile, [parse_oscdump_line(line) for line in lines])


def case_pythonosc(profile):
    try:
        from pythonosc.dispatcher import Dispatcher
        from pythonosc.osc_server import BlockingOSCUDPServer
    except ImportError:
        venv_python = os.environ.get("DEPTHCAP_TEST_PYTHON", "")
        # A virtualenv's python is a link to the base interpreter: compare the paths as given.
        if venv_python and os.path.exists(venv_python) and os.path.abspath(venv_python) != os.path.abspath(
                sys.executable) and not os.environ.get("RECEIVERS_TEST_REEXEC"):
            os.environ["RECEIVERS_TEST_REEXEC"] = "1"
            os.execv(venv_python, [venv_python] + sys.argv)
        skip("python-osc is not installed in the test virtualenv (%s): tools/deps installs it from PyPI" % (
            venv_python or "DEPTHCAP_TEST_PYTHON unset"))
    received = []
    dispatcher = Dispatcher()
    dispatcher.set_default_handler(lambda address, *args: received.append((address, tags_of(args), list(args))))
    server = BlockingOSCUDPServer(("127.0.0.1", 0), dispatcher)
    server.timeout = 0.2
    port = server.server_address[1]
    try:
        cmd = shlex.split(os.environ["OSC_FIXTURE_SENDER"]) + [
            "--port", str(port), "--profile", profile, "--units", UNITS[profile], "--frames", str(FRAMES)]
        sender = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + WAIT_S * 4
        quiet_since = None
        while time.monotonic() < deadline:
            before = len(received)
            server.handle_request()
            # The sender is done and nothing more comes: stop waiting.
            if len(received) == before and sender.poll() is not None:
                quiet_since = quiet_since or time.monotonic()
                if time.monotonic() - quiet_since > 2:
                    break
            else:
                quiet_since = None
            if received and received[-1][0] == LAST[profile] and (
                    profile != "touchdesigner" or received[-1][2] == [0.0]):
                break
        out, err = sender.communicate(timeout=WAIT_S)
        if sender.returncode != 0:
            fail("sender failed (%d): %s%s" % (sender.returncode, out, err))
        print(out.strip())
    finally:
        server.server_close()
    compare(profile, received)


def read_lines_until(stream, done, what):
    """Lines of a child's pipe until done(line) or WAIT_S; fails when done never came."""
    import selectors
    os.set_blocking(stream.fileno(), False)
    sel = selectors.DefaultSelector()
    sel.register(stream, selectors.EVENT_READ)
    lines, buffered, deadline = [], "", time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        if not sel.select(timeout=0.2):
            continue
        chunk = stream.read()
        if not chunk:
            break
        buffered += chunk
        *complete, buffered = buffered.split("\n")
        for line in complete:
            lines.append(line)
            if done(line):
                return lines
    fail("%s printed %d lines, never the last one within %d s:\n%s" % (what, len(lines), WAIT_S, "\n".join(lines)))


def case_pd():
    """docs/examples/depthcap-receive.pd in Pure Data: the joints through the chain the
    docs give ([oscparse] -> [route depthcap] -> [route user] -> [route \\1] ...)."""
    pd = shutil.which("pd") or shutil.which("puredata")
    if pd is None:
        skip("Pure Data is not installed (Debian package puredata-core; tools/deps installs it)")
    example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "docs", "examples",
                           "depthcap-receive.pd")
    with open(example) as f:
        patch = f.read()
    if "netreceive -u -b 9000;" not in patch:
        fail("the example patch does not listen with [netreceive -u -b 9000]")
    port = free_port()
    folder = tempfile.mkdtemp(prefix="depthcap-pd-")
    path = os.path.join(folder, "receive.pd")
    with open(path, "w") as f:
        f.write(patch.replace("netreceive -u -b 9000;", "netreceive -u -b %d;" % port))
    proc = subprocess.Popen([pd, "-nogui", "-nrt", "-noaudio", "-nomidi", "-stderr", "-open", path],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        wait_bound(port, proc, "pd")
        run_sender("depthcap", port)
        lines = read_lines_until(proc.stderr, lambda line: line.startswith("leave:"), "pd")
    finally:
        stop(proc)
        shutil.rmtree(folder, ignore_errors=True)
    printed = {}
    for line in lines:
        name, _, values = line.partition(": ")
        printed.setdefault(name, []).append(values.split())
    if printed.get("enter") != [["1"]] or printed.get("leave") != [["1"]]:
        fail("enter/leave as Pd printed them: %r / %r" % (printed.get("enter"), printed.get("leave")))
    for joint, j in (("head", 0), ("r_hand", 8), ("l_hand", 5)):
        got = printed.get(joint, [])
        if len(got) != FRAMES:
            fail("Pd printed %d %s lines, %d frames were sent:\n%s" % (len(got), joint, FRAMES, "\n".join(lines)))
        for k, values in enumerate(got):
            _, x, y, z, c = fixture(k, FRAMES)["joints"][j]
            want = list(convert(x, y, z, "m")) + [c]
            if len(values) != 4 or any(abs(float(a) - b) > 1e-5 + 1e-5 * abs(b) for a, b in zip(values, want)):
                fail("frame %d %s: Pd printed %r, expected %r" % (k, joint, values, want))
    status = printed.get("status", [])
    if status != [["30", "streaming", "fixture.db", str(FRAMES), "0", "1.5", "0", "1", "0"]]:
        fail("the heartbeat as Pd printed it: %r" % status)
    print("pd: head, r_hand and l_hand of all %d frames, enter, leave and the heartbeat arrived through "
          "the example patch" % FRAMES)


def watch(args, timeout=WAIT_S * 2):
    cmd = [sys.executable, os.environ["DEPTHCAP_WATCH"]] + args
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True), timeout


def finish(proc, timeout):
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate(timeout=5)
        fail("depthcap-watch did not exit within %d s" % timeout)
    return proc.returncode, out, err


def case_watch(kind):
    port = free_port()
    if kind == "watch_timeout":
        rc, out, err = finish(*watch(["--port", str(port), "--once", "--timeout", "1"]))
        want = "no OSC received on 127.0.0.1:%d in 1 s — is depthcapd running and sending there?" % port
        if rc != 1 or want not in err:
            fail("expected exit 1 and %r; got %d, %r %r" % (want, rc, out, err))
        print("depthcap-watch said: " + err.strip())
        return
    if kind == "watch_wrong_profile":
        proc, t = watch(["--port", str(port), "--once", "--timeout", "3"])
        wait_bound(port, proc, "depthcap-watch")
        run_sender("osceleton", port, frames=3, receiver_may_quit=True)
        rc, out, err = finish(proc, t)
        if rc != 1 or "is the target's profile 'depthcap'?" not in err:
            fail("expected exit 1 and a question about the profile; got %d, %r %r" % (rc, out, err))
        print("depthcap-watch said: " + err.strip())
        return
    count = 1 if kind == "watch_once" else FRAMES
    proc, t = watch(["--port", str(port)] + (["--once"] if count == 1 else ["--count", str(count)]) +
                    ["--timeout", str(WAIT_S)])
    wait_bound(port, proc, "depthcap-watch")
    run_sender("depthcap", port, receiver_may_quit=True)
    rc, out, err = finish(proc, t)
    if rc != 0:
        fail("depthcap-watch exited %d: %s%s" % (rc, out, err))
    lines = out.splitlines()
    joint_lines = [line for line in lines if line.split() and line.split()[0] in JOINTS]
    if len(joint_lines) != 15:
        fail("expected 15 joint lines in the view, got %d:\n%s" % (len(joint_lines), out))
    last = fixture(count - 1, FRAMES)
    head = convert(*last["joints"][0][1:4], "m")
    want_head = "head %9.3f %9.3f %9.3f %6.2f" % (head + (last["joints"][0][4],))
    if " ".join(want_head.split()) not in [" ".join(line.split()) for line in joint_lines]:
        fail("no line %r in the view:\n%s" % (want_head, out))
    if "user 1     frame %d" % last["frame"] not in out:
        fail("the view does not show frame %d:\n%s" % (last["frame"], out))
    if count > 1:
        summaries = [line for line in lines if line.startswith("frame ")]
        want = ["frame %d user 1" % (1000 + k) for k in range(count)]
        if [s.split(":")[0] for s in summaries] != want:
            fail("frame lines %r, expected %r" % (summaries, want))
        if "fixture_motion_%d" % ((count - 1) % 3) not in out or "progress 100%" not in out:
            fail("the view does not show the last motion at 100%%:\n%s" % out)
    print(out)


def main():
    if len(sys.argv) != 2:
        fail("usage: receivers_test.py CASE")
    case = sys.argv[1]
    for var in ("OSC_FIXTURE_SENDER", "DEPTHCAP_WATCH"):
        if var not in os.environ:
            fail(var + " is not set (ctest sets it)")
    if case.startswith("oscdump_"):
        case_oscdump(case[len("oscdump_"):])
    elif case.startswith("pythonosc_"):
        case_pythonosc(case[len("pythonosc_"):])
    elif case.startswith("watch_"):
        case_watch(case)
    elif case == "pd_depthcap":
        case_pd()
    else:
        fail("unknown case " + case)


if __name__ == "__main__":
    main()
