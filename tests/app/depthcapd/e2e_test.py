#!/usr/bin/env python3
"""depthcapd end to end, with OSC receivers we did not write (oscdump of liblo-tools,
python-osc) on 127.0.0.1 only.

  e2e_test.py CASE            (exit 0 pass, 1 fail, 77 skipped with the reason)
  e2e_test.py --inputs DIR    makes the shared inputs in DIR (the ctest fixture
                              daemon_e2e_inputs); each case then copies them

Environment: DEPTHCAPD and DEPTHCAP (the executables), DEPTHCAP_UNDER_EMULATOR=1 in
a cross build run under qemu (every case skips: they start the executables directly),
PYTHON_OSC_PYTHON (a python with python-osc; default: this one). Every input is made
here: a small motion database from the synthetic motions (depthcap db enroll
--synthetic) and an .oni recording of the virtual camera (depthcap record).
"""
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
from case_script import Skip, apply_sql, run_case  # noqa: E402
from joint_model_file import tiny_joint_model  # noqa: E402

DEPTHCAPD = os.environ["DEPTHCAPD"]
DEPTHCAP = os.environ["DEPTHCAP"]
UNDER_EMULATOR = os.environ.get("DEPTHCAP_UNDER_EMULATOR") == "1"
FRAMES = 30
URI = "depthcap-virtual://synthetic?motion=squat&distance=3000"
# Recorded at 10 fps: on a loaded machine the recorder, stopping, may catch frames of
# a 30 fps camera beyond the count ("holds 33 frames, the camera delivered 30").
RECORD_URI = URI + "&fps=10"
JOINTS = ["head", "neck", "torso", "l_shoulder", "l_elbow", "l_hand", "r_shoulder", "r_elbow", "r_hand",
          "l_hip", "l_knee", "l_foot", "r_hip", "r_knee", "r_foot"]
PROFILES = ["depthcap", "osceleton", "touchdesigner"]
TIMEOUT = 60  # seconds: the longest any one wait may take
# The log line of a configuration a reload refused (followed by the identity kept).
REFUSED = "configuration refused, the running one is kept (database reload failed, keeping identity "


def fail(msg):
    raise AssertionError(msg)


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run(argv, **kw):
    r = subprocess.run(argv, capture_output=True, text=True, timeout=300, **kw)
    if r.returncode != 0:
        fail("%s failed (%d): %s%s" % (" ".join(argv), r.returncode, r.stdout, r.stderr))
    return r


INPUT_FILES = ("db1.db", "db2.db", "squat.oni")


def record(oni):
    # Debian's OpenNI2 .oni writer/player crashes now and then when other OpenNI2
    # processes run on the machine (cmake/Targets.cmake), and a loaded machine can
    # make the recorder overshoot: a failed recording is made again, at most twice.
    argv = [DEPTHCAP, "record", RECORD_URI, oni, "--frames", str(FRAMES)]
    for attempt in range(3):
        r = subprocess.run(argv, capture_output=True, text=True, timeout=300)
        if r.returncode == 0 or attempt == 2:
            break
        print("note: depthcap record failed (%d: %s); recording again" % (r.returncode, r.stderr.strip()))
    if r.returncode != 0:
        fail("%s failed (%d): %s%s" % (" ".join(argv), r.returncode, r.stdout, r.stderr))


def make_inputs(folder):
    """db1 (squat, high_wave), db2 (+ punch) and an .oni of FRAMES frames, in folder."""
    os.makedirs(folder, exist_ok=True)
    for name in INPUT_FILES:
        if os.path.exists(os.path.join(folder, name)):
            os.remove(os.path.join(folder, name))
    run([DEPTHCAP, "db", "enroll", os.path.join(folder, "db1.db"), "--synthetic", "squat,high_wave"])
    run([DEPTHCAP, "db", "enroll", os.path.join(folder, "db2.db"), "--synthetic", "squat,high_wave,punch"])
    record(os.path.join(folder, "squat.oni"))


class Inputs:
    """A temp folder of the case's own with copies of the inputs that make_inputs made in
    DEPTHCAP_E2E_INPUTS (the fixture), or made here when that is unset."""

    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="depthcapd-e2e-")
        self.db1 = os.path.join(self.dir, "db1.db")
        self.db2 = os.path.join(self.dir, "db2.db")
        self.oni = os.path.join(self.dir, "squat.oni")
        self.run_dir = os.path.join(self.dir, "run")
        shared = os.environ.get("DEPTHCAP_E2E_INPUTS")
        if not shared:
            make_inputs(self.dir)
            return
        for name in INPUT_FILES:
            source = os.path.join(shared, name)
            if not os.path.isfile(source):
                fail("%s is missing: run the fixture daemon_e2e_inputs first (ctest does)" % source)
            shutil.copy(source, self.dir)

    def identity(self):
        with open(os.path.join(self.run_dir, "database.identity")) as f:
            return f.read().strip()

    def db_identity(self, path):
        r = run([DEPTHCAP, "db", "info", path])
        return re.search(r"identity: (\S+)", r.stdout).group(1)

    def cleanup(self):
        shutil.rmtree(self.dir, ignore_errors=True)


class Daemon:
    def __init__(self, inputs, args, env=None, shortcuts=True):
        self.log_path = os.path.join(inputs.dir, "depthcapd-%d.log" % time.monotonic_ns())
        self.log = open(self.log_path, "w")
        argv = [DEPTHCAPD] + (["--database", inputs.db1, "--runtime-dir", inputs.run_dir] if shortcuts else []) + args
        full_env = dict(os.environ)
        full_env.update(env or {})
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=self.log, text=True, env=full_env)

    def wait(self, timeout=TIMEOUT):
        try:
            out, _ = self.proc.communicate(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.communicate()
            fail("depthcapd did not finish within %d s; log:\n%s" % (timeout, self.text()))
        self.log.close()
        return self.proc.returncode, out

    def text(self):
        if not self.log.closed:  # closed once the daemon has been waited for
            self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def signal(self, sig):
        self.proc.send_signal(sig)

    def stop_cleanly(self, what="SIGTERM", while_stopping=None):
        """Sends SIGTERM, calls while_stopping() (if given) before waiting, and fails
        ("<what>: exit N") unless the daemon exits with status 0 within 15 s; returns
        its standard output."""
        self.signal(signal.SIGTERM)
        if while_stopping is not None:
            while_stopping()
        rc, out = self.wait(timeout=15)
        if rc != 0:
            fail("%s: exit %d" % (what, rc))
        return out


# Receivers ---------------------------------------------------------------------------

class RawReceiver:
    """Our own UDP socket: every datagram as bytes, for the byte-identical comparison."""

    def __init__(self):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.settimeout(0.2)
        self.port = self.sock.getsockname()[1]
        self.datagrams = []

    def drain(self, quiet_s=0.5, limit_s=TIMEOUT, first_s=0):
        """Reads until nothing came for quiet_s (or limit_s passed). first_s: the quiet
        time starts only with this call's first datagram, if it comes within first_s
        (a daemon that starts, or goes on, slowly on a loaded machine)."""
        end = time.monotonic() + limit_s
        last = time.monotonic() + first_s
        while time.monotonic() < end and time.monotonic() - last < quiet_s:
            try:
                self.datagrams.append(self.sock.recv(65536))
                last = time.monotonic()
            except socket.timeout:
                pass
        return self.datagrams


class Oscdump:
    """oscdump (liblo-tools) on a port of ours; its text output, bundle by bundle."""

    def __init__(self):
        if shutil.which("oscdump") is None:
            raise Skip("oscdump (liblo-tools) is not installed")
        self.port = free_port()
        self.proc = subprocess.Popen(["oscdump", "-L", str(self.port)], stdout=subprocess.PIPE,
                                     stderr=subprocess.DEVNULL, text=True)
        self.lines = []
        self.last = time.monotonic()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()
        time.sleep(0.3)  # bound before the daemon sends

    def _read(self):
        for line in self.proc.stdout:
            self.lines.append(line)
            self.last = time.monotonic()

    def stop(self, quiet_s=1.0):
        """Its output once it printed nothing for quiet_s (it may lag behind a burst)."""
        end = time.monotonic() + TIMEOUT
        while time.monotonic() < end and time.monotonic() - self.last < quiet_s:
            time.sleep(0.05)
        self.proc.terminate()
        self.proc.wait(timeout=10)
        self.reader.join(timeout=10)
        return "".join(self.lines)

    @staticmethod
    def bundles(text):
        """[(address, [args as text])] per bundle: oscdump prints each message of a
        bundle with that bundle's time stamp."""
        out, stamp = [], None
        for line in text.splitlines():
            parts = line.split(" ", 3)
            if len(parts) < 3:
                continue
            args = parts[3].split(" ") if len(parts) > 3 else []
            if parts[0] != stamp:
                out.append([])
                stamp = parts[0]
            out[-1].append((parts[1], [a.strip('"') for a in args]))
        return out


def python_osc_messages(datagrams):
    """Every datagram parsed by python-osc, as [(address, [args])] per datagram."""
    from pythonosc.osc_packet import OscPacket
    out = []
    for d in datagrams:
        packet = OscPacket(d)
        out.append([(m.message.address, list(m.message.params)) for m in packet.messages])
    return out


def require_python_osc():
    """python-osc here, or this case re-run by the test virtualenv's python (tools/deps
    makes <source>/.venv-test with it)."""
    try:
        import pythonosc  # noqa: F401
        return
    except ImportError:
        pass
    venv = os.path.join(os.environ.get("DEPTHCAP_SOURCE_DIR", ""), ".venv-test", "bin", "python")
    if os.path.exists(venv) and not os.environ.get("DEPTHCAP_E2E_IN_VENV"):
        sys.stdout.flush()
        os.environ["DEPTHCAP_E2E_IN_VENV"] = "1"
        os.execv(venv, [venv] + sys.argv)
    raise Skip("python-osc is not installed (tools/deps installs it into .venv-test)")


# What each profile's frame bundles look like (docs/osc.md) -----------------------

TD_NAMES = {"head": "head", "neck": "neck", "torso": "torso", "shoulder_l": "l_shoulder", "elbow_l": "l_elbow",
            "hand_l": "l_hand", "shoulder_r": "r_shoulder", "elbow_r": "r_elbow", "hand_r": "r_hand",
            "hip_l": "l_hip", "knee_l": "l_knee", "foot_l": "l_foot", "hip_r": "r_hip", "knee_r": "r_knee",
            "foot_r": "r_foot"}
DEPTHCAP_JOINT = re.compile(r"^/depthcap/user/1/joint/([a-z_]+)$")
TD_CHANNEL = re.compile(r"^/p1/([a-z_]+):t([xyz])$")


def bundle_frame(profile, bundle):
    """(frame number, {joint: [x, y, z, confidence or None]}) of one bundle; number None
    when the bundle is no frame (an event, the heartbeat)."""
    number, joints = None, {}
    for address, args in bundle:
        if profile == "depthcap":
            if address == "/depthcap/user/1/frame":
                number = int(args[0])
            m = DEPTHCAP_JOINT.match(address)
            if m:
                joints[m.group(1)] = [float(a) for a in args[0:4]]
        elif profile == "osceleton":
            if address == "/depthcap/frame":
                number = int(args[1])
            elif address == "/joint":
                joints[args[0]] = [float(a) for a in args[2:5]] + [None]
        else:
            if address == "/p1/frame":
                number = int(args[0])
            m = TD_CHANNEL.match(address)
            if m:
                joint = joints.setdefault(TD_NAMES[m.group(1)], [None, None, None, None])
                joint["xyz".index(m.group(2))] = float(args[0])
    return number, joints


def frame_bundles(profile, bundles):
    """[(frame number, {joint: [x, y, z, confidence]})], the parts of a split frame merged."""
    frames = []
    for bundle in bundles:
        number, joints = bundle_frame(profile, bundle)
        if number is None:
            continue
        if frames and frames[-1][0] == number:
            frames[-1][1].update(joints)
        else:
            frames.append((number, joints))
    return frames


def check_stream(profile, frames, sent, reference=None):
    """Every frame once, in order, with its joints; `reference` (the depthcap profile's
    frames of the same run, in metres) gives the positions (the osceleton profile's in
    its own normalised units) and which joints OSCeleton sends (confidence >= 0.5)."""
    if len(frames) != sent:
        fail("%s: %d frames received, depthcapd sent %d" % (profile, len(frames), sent))
    numbers = [n for n, _ in frames]
    if numbers != list(range(numbers[0], numbers[0] + len(numbers))):
        fail("%s: frames out of order or missing: %s" % (profile, numbers))
    for i, (n, joints) in enumerate(frames):
        expected = JOINTS
        if reference is not None and profile == "osceleton":
            expected = [j for j in JOINTS if reference[i][1][j][3] >= 0.5]
        if sorted(joints) != sorted(expected):
            fail("%s: frame %d has joints %s, expected %s" % (profile, n, sorted(joints), sorted(expected)))
        if reference is None:
            continue
        for j in expected:
            want = reference[i][1][j][:3]
            if profile == "osceleton":
                want = normalised(*want)
            if any(abs(a - b) > 2e-5 for a, b in zip(joints[j][:3], want)):
                fail("%s: frame %d %s at %s, the depthcap profile says %s" % (profile, n, j, joints[j], want))


def normalised(x, y, z):
    """Metres as OSCeleton's normalised units, the osceleton profile's own (docs/osc.md):
    x grows to the picture's right (+X), y downwards, z = mm * 7.8125 / 10000."""
    return (1280 + 1000 * x) / 2560, (960 - 1000 * y) / 1920, 1000 * z * 7.8125 / 10000


def check_profiles(streams, sent):
    """streams: {profile: frames} of one run; the depthcap profile is the reference."""
    check_stream("depthcap", streams["depthcap"], sent)
    for p in PROFILES[1:]:
        check_stream(p, streams[p], sent, reference=streams["depthcap"])


def sent_frames(stdout):
    m = re.search(r"frames (\d+), sent (\d+), dropped (\d+)", stdout)
    if not m:
        fail("no --stats line in: " + stdout)
    return int(m.group(1)), int(m.group(2)), int(m.group(3))


# Cases -------------------------------------------------------------------------------

def case_help(inputs):
    r = run([DEPTHCAPD, "--help"])
    for option in ["--config", "--check-config", "--set", "--camera", "--database", "--target", "--frames",
                   "--deterministic"]:
        if option not in r.stdout:
            fail("--help does not mention " + option)
    # A bad command line: exit 2, with what is wrong, before anything is opened.
    for argv, needle in ((["--frames", "many"], "--frames"),
                         (["--frames", "0"], "at least 1, not 0; leave it out to run until stopped"),
                         (["--set", "matching.window"], "expected section.key=value"),
                         (["--set", "=3"], "expected section.key=value"),
                         (["--target", "osc@127.0.0.1:9000"], "unknown OSC profile 'osc'"),
                         (["--target", "depthcap@127.0.0.1:0"], "the port must be between 1 and 65535, not 0"),
                         (["--target", "depthcap@127.0.0.1:65536"], "between 1 and 65535, not 65536"),
                         (["--target", "depthcap@127.0.0.1:9000", "--target", "depthcap@127.0.0.1:9000"],
                          "is given twice"),
                         (["--frame", "3"], "did you mean '--frames'?")):
        bad = subprocess.run([DEPTHCAPD] + argv, capture_output=True, text=True, timeout=30)
        if bad.returncode != 2 or needle not in bad.stderr:
            fail("depthcapd %s: exit %d (expected 2 and %r): %s" % (" ".join(argv), bad.returncode, needle,
                                                                   bad.stderr))


def case_oscdump(inputs):
    """Every frame's joints, in order, in each profile, to three oscdump at once."""
    dumps = {p: Oscdump() for p in PROFILES}
    args = ["--camera", inputs.oni, "--deterministic", "--frames", str(FRAMES), "--stats"]
    for p, d in dumps.items():
        args += ["--target", "%s@127.0.0.1:%d" % (p, d.port)]
    rc, out = Daemon(inputs, args).wait()
    if rc != 0:
        fail("depthcapd exit %d" % rc)
    frames, sent, dropped = sent_frames(out)
    if frames != FRAMES or dropped != 0:
        fail("deterministic run: %d frames, %d dropped" % (frames, dropped))
    check_profiles({p: frame_bundles(p, Oscdump.bundles(d.stop())) for p, d in dumps.items()}, sent)


def case_joint_model(inputs):
    """A database with a joint model: the daemon says so, streams every frame's joints
    to oscdump in each profile, and its skeletons differ from the morphological run's."""
    model = os.path.join(inputs.dir, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(30))
    learned = os.path.join(inputs.dir, "learned.db")
    run([DEPTHCAP, "db", "create", learned, "--joint-model", model])
    run([DEPTHCAP, "db", "enroll", learned, "--synthetic", "squat,high_wave"])
    streams = []
    for db in (learned, inputs.db1):
        dumps = {p: Oscdump() for p in PROFILES}
        args = ["--camera", inputs.oni, "--deterministic", "--frames", str(FRAMES), "--stats", "--database", db]
        for p, d in dumps.items():
            args += ["--target", "%s@127.0.0.1:%d" % (p, d.port)]
        daemon = Daemon(inputs, args)
        rc, out = daemon.wait()
        if rc != 0:
            fail("depthcapd exit %d" % rc)
        said = "live skeleton joint model" if db == learned else "live skeleton morphological"
        with open(daemon.log_path) as f:
            log = f.read()
        if said not in log:
            fail("the log does not say '%s':\n%s" % (said, log))
        _, sent, _ = sent_frames(out)
        frames = {p: frame_bundles(p, Oscdump.bundles(d.stop())) for p, d in dumps.items()}
        check_profiles(frames, sent)
        streams.append(frames["depthcap"])
    if [joints for _, joints in streams[0]] == [joints for _, joints in streams[1]]:
        fail("the joint model's run sent the morphological run's skeletons")


def deterministic_run(inputs, extra_args=(), first_s=0):
    """depthcapd --deterministic on the recording for FRAMES frames, to a RawReceiver per
    profile, each drained until 1 s passes quiet (waiting first_s for the first
    datagram); fails unless it exits 0. Returns (the receivers by profile, its stdout)."""
    receivers = {p: RawReceiver() for p in PROFILES}
    args = ["--camera", inputs.oni, "--deterministic", "--frames", str(FRAMES)] + list(extra_args)
    for p, r in receivers.items():
        args += ["--target", "%s@127.0.0.1:%d" % (p, r.port)]
    d = Daemon(inputs, args)
    for r in receivers.values():
        r.drain(quiet_s=1.0, first_s=first_s)
    rc, out = d.wait()
    if rc != 0:
        fail("depthcapd exit %d" % rc)
    return receivers, out


def case_python_osc(inputs):
    require_python_osc()
    receivers, out = deterministic_run(inputs, ["--stats"])
    _, sent, _ = sent_frames(out)
    check_profiles({p: frame_bundles(p, python_osc_messages(r.datagrams)) for p, r in receivers.items()}, sent)


def case_replay(inputs):
    """The same recording twice: the same datagrams, byte for byte, in every profile."""
    runs = []
    for _ in range(2):
        receivers, _ = deterministic_run(inputs, first_s=TIMEOUT)
        runs.append({p: r.datagrams for p, r in receivers.items()})
    for p in PROFILES:
        a, b = runs[0][p], runs[1][p]
        if len(a) < FRAMES // 2:
            fail("%s: only %d datagrams" % (p, len(a)))
        if a != b:
            first = next((i for i, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
            fail("%s: the runs differ from datagram %d of %d/%d" % (p, first, len(a), len(b)))


def wait_for(predicate, what, limit_s=TIMEOUT):
    end = time.monotonic() + limit_s
    while time.monotonic() < end:
        if predicate():
            return
        time.sleep(0.05)
    fail("timed out waiting for " + what)


def case_reload(inputs):
    """SIGHUP with a new database while streaming; then a corrupt one keeps the old."""
    receiver = RawReceiver()
    live = inputs.db1 + ".live"
    shutil.copy(inputs.db1, live)
    d = Daemon(inputs, ["--camera", URI, "--database", live, "--target", "depthcap@127.0.0.1:%d" % receiver.port])
    try:
        first = inputs.db_identity(inputs.db1)
        wait_for(lambda: os.path.exists(os.path.join(inputs.run_dir, "database.identity")) and
                 inputs.identity() == first, "the first identity")
        receiver.drain(quiet_s=0.1, limit_s=2)
        if not receiver.datagrams:
            fail("no datagrams before the reload")
        os.replace(shutil.copy(inputs.db2, live + ".tmp"), live)  # a new file, atomically
        d.signal(signal.SIGHUP)
        second = inputs.db_identity(inputs.db2)
        wait_for(lambda: inputs.identity() == second, "the new identity %s" % second)
        before = len(receiver.datagrams)
        receiver.drain(quiet_s=0.1, limit_s=1)
        if len(receiver.datagrams) <= before:
            fail("the stream stopped after the reload")
        with open(live + ".tmp", "wb") as f:
            f.write(b"this is not an SQLite database" * 100)
        os.replace(live + ".tmp", live)
        d.signal(signal.SIGHUP)
        wait_for(lambda: "database reload failed" in d.text(), "the failed reload in the log")
        if inputs.identity() != second:
            fail("a corrupt database changed the identity file")
        before = len(receiver.datagrams)
        receiver.drain(quiet_s=0.1, limit_s=1)
        if len(receiver.datagrams) <= before:
            fail("the stream stopped after a failed reload")
        d.stop_cleanly()
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def with_sql(source, path, statement):
    """A copy of `source` at `path` with one SQL statement applied (no depthcap write)."""
    shutil.copy(source, path)
    apply_sql(path, statement)
    return path


def case_identity(inputs):
    """A database whose stored identity is not the one its motions give (zeroed, or a
    motion's UUID changed): refused at start and on reload, as `db verify` refuses it;
    the identity file keeps the computed identity of the database in use."""
    zeroed = with_sql(inputs.db2, os.path.join(inputs.dir, "zeroed.db"),
                      "UPDATE meta SET value = '0000000000000000' WHERE key = 'identity'")
    moved = with_sql(inputs.db2, os.path.join(inputs.dir, "moved.db"),
                     "UPDATE motions SET uuid = '00000000-0000-4000-8000-000000000000' WHERE id = 1")
    for bad in (zeroed, moved):
        if subprocess.run([DEPTHCAP, "db", "verify", bad], capture_output=True, timeout=120).returncode == 0:
            fail("db verify accepted " + bad)
    d = Daemon(inputs, ["--camera", URI, "--database", zeroed, "--target", "depthcap@127.0.0.1:%d" % free_port()])
    rc, _ = d.wait()
    with open(d.log_path) as f:
        log = f.read()
    if rc == 0 or "identity 0000000000000000 in meta, content gives" not in log:
        fail("started on a zeroed identity: exit %d, log:\n%s" % (rc, log))
    if os.path.exists(os.path.join(inputs.run_dir, "database.identity")):
        fail("a refused database wrote the identity file")
    live = inputs.db1 + ".live"
    shutil.copy(inputs.db1, live)
    receiver = RawReceiver()
    d = Daemon(inputs, ["--camera", URI, "--database", live, "--target", "depthcap@127.0.0.1:%d" % receiver.port])
    try:
        first = inputs.db_identity(inputs.db1)
        wait_for(lambda: os.path.exists(os.path.join(inputs.run_dir, "database.identity")) and
                 inputs.identity() == first, "the first identity")
        for n, bad in enumerate((zeroed, moved), start=1):
            os.replace(shutil.copy(bad, live + ".tmp"), live)
            d.signal(signal.SIGHUP)
            wait_for(lambda: d.text().count("database reload failed") == n, "failed reload %d in the log" % n)
            if inputs.identity() != first:
                fail("%s changed the identity file to %s" % (bad, inputs.identity()))
        if d.text().count("in meta, content gives") != 2:
            fail("the refusals do not name the identity mismatch:\n" + d.text())
        before = len(receiver.drain(quiet_s=0.1, limit_s=1))
        if len(receiver.drain(quiet_s=0.1, limit_s=6, first_s=5)) <= before:
            fail("the stream stopped after the refused reloads")
        d.stop_cleanly()
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def notify_socket(dir):
    path = os.path.join(dir, "notify.sock")
    s = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    s.bind(path)
    s.settimeout(0.2)
    return s, path


def read_notifications(sock, until, limit_s=TIMEOUT):
    """(monotonic time, text) per datagram until until(list) or limit_s."""
    got, end = [], time.monotonic() + limit_s
    while time.monotonic() < end and not until(got):
        try:
            got.append((time.monotonic(), sock.recv(4096).decode()))
        except socket.timeout:
            pass
    return got


def case_notify(inputs):
    """READY=1, STATUS= lines, WATCHDOG=1 while frames flow and while a lost camera is retried."""
    sock, path = notify_socket(inputs.dir)
    # A finite live camera (an .oni without repeat would end the daemon): a folder of
    # raw frames played once, 2 s at 30 fps, then removed so it cannot be reopened.
    folder = os.path.join(inputs.dir, "vanishing")
    os.mkdir(folder)
    for n in range(60):
        with open(os.path.join(folder, "%03d.u16" % n), "wb") as f:
            f.write(b"\x00\x0b" * (320 * 240))  # 2816 mm everywhere
    oni = "depthcap-virtual://raw?dir=%s&loop=0" % folder
    env = {"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "1000000"}
    d = Daemon(inputs, ["--camera", oni], env=env)
    try:
        got = read_notifications(sock, lambda g: any("READY=1" in t for _, t in g))
        texts = [t for _, t in got]
        if not any("READY=1" in t for t in texts):
            fail("no READY=1: %s" % texts)
        if not any(t.startswith("STATUS=waiting for camera (%s)" % oni) for t in texts):
            fail("no STATUS= before READY: %s" % texts)
        got = read_notifications(sock, lambda g: any(t.startswith("STATUS=camera streaming") for _, t in g))
        if not any(t.startswith("STATUS=camera streaming") for _, t in got) or "camera open" not in d.text():
            fail("the camera did not open:\n" + d.text())
        shutil.rmtree(folder)  # the frames play to their end (2 s); then they cannot be reopened
        got = read_notifications(sock, lambda g: any("reconnecting" in t for _, t in g))
        texts = [t for _, t in got]
        if not any("WATCHDOG=1" in t for t in texts):
            fail("no WATCHDOG=1 while frames flowed: %s" % texts)
        # Frames have stopped and the reopen attempts fail: a reported outage being
        # retried, so the watchdog goes on (a capture stuck with no attempts at all
        # stops it: tests/app/depthcapd/service_test.cc).
        tail = read_notifications(sock, lambda g: sum(t.startswith("STATUS=") for _, t in g) >= 3)
        texts = [t for _, t in tail]
        after = texts[next(i for i, t in enumerate(texts) if t.startswith("STATUS=")) + 1:]
        if not any("WATCHDOG=1" in t for t in after):
            fail("no WATCHDOG=1 while the lost camera was retried: %s" % texts)
        if not any("reconnecting" in t for t in texts if t.startswith("STATUS=")):
            fail("STATUS= does not say the camera is reconnecting: %s" % texts)

        def stopping():  # STOPPING=1 comes between the SIGTERM and the exit
            stop = read_notifications(sock, lambda g: any("STOPPING=1" in t for _, t in g), limit_s=15)
            if not any("STOPPING=1" in t for _, t in stop):
                fail("no STOPPING=1 after SIGTERM")
        d.stop_cleanly(while_stopping=stopping)
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def case_camera_later(inputs):
    """A camera that is not there at start (an .oni made only later): READY=1 all the
    same, STATUS= says what it waits for and why, the wait is logged once and the
    watchdog fed; once the file appears, frames flow and STATUS= shows their rate."""
    require_python_osc()
    sock, path = notify_socket(inputs.dir)
    later = os.path.join(inputs.dir, "later.oni")
    receiver = RawReceiver()
    env = {"NOTIFY_SOCKET": path, "WATCHDOG_USEC": "1000000"}
    d = Daemon(inputs, ["--camera", later, "--set", "camera.repeat=true", "--set", "camera.reconnect_min_s=0.1",
                        "--set", "camera.reconnect_max_s=0.4", "--target", "depthcap@127.0.0.1:%d" % receiver.port],
               env=env)
    try:
        waiting = "STATUS=waiting for camera (%s): " % later
        got = read_notifications(sock, lambda g: sum(t.startswith(waiting) for _, t in g) >= 3)
        texts = [t for _, t in got]
        if not any("READY=1" in t for t in texts):
            fail("no READY=1 without a camera: %s" % texts)
        said = [t for t in texts if t.startswith(waiting)]
        if len(said) < 3 or not any("opening" not in t for t in said):
            fail("STATUS= does not say why the camera is awaited: %s" % texts)
        first = next(i for i, t in enumerate(texts) if t.startswith(waiting))
        if not any("WATCHDOG=1" in t for t in texts[first + 1:]):
            fail("no WATCHDOG=1 while the camera was awaited: %s" % texts)
        if d.text().count("waiting for camera") != 1:
            fail("the wait is not logged exactly once:\n" + d.text())
        if any(m[0] == "/depthcap/user/1/frame" for m in flat_messages(receiver.drain(quiet_s=0.1, limit_s=0.5))):
            fail("frames without a camera")
        shutil.copy(inputs.oni, later + ".tmp")
        os.replace(later + ".tmp", later)
        streaming = re.compile(r"^STATUS=camera streaming: .*; ([0-9]+\.[0-9]) fps")
        got = read_notifications(sock, lambda g: any(streaming.match(t) and float(streaming.match(t).group(1)) > 0
                                                     for _, t in g))
        rates = [streaming.match(t).group(1) for _, t in got if streaming.match(t)]
        if not any(float(r) > 0 for r in rates):
            fail("no STATUS= with a frame rate once the camera appeared: %s" % [t for _, t in got])
        frames = [m for m in flat_messages(receiver.drain(quiet_s=0.3, limit_s=2)) if m[0] == "/depthcap/user/1/frame"]
        if not frames:
            fail("no frames at the receiver once the camera appeared")
        if "camera open" not in d.text():
            fail("the camera's opening is not logged:\n" + d.text())
        d.stop_cleanly()
        print("camera later: READY=1 and %d waiting STATUS= lines, then %d frames at %s fps" % (
            len(said), len(frames), rates[-1]))
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def flat_messages(datagrams):
    """python-osc's reading of the datagrams: [(address, [args])] in order."""
    return [m for datagram in python_osc_messages(datagrams) for m in datagram]


def user_events(messages, ids=None):
    """(index, "enter"/"leave"/"frame") of the depthcap profile's user messages, of any
    user; the users' ids in order of the messages appended to `ids` when given."""
    out = []
    for i, (address, args) in enumerate(messages):
        m = re.fullmatch(r"/depthcap/user/(\d+)/frame", address)
        if address in ("/depthcap/user/enter", "/depthcap/user/leave"):
            out.append((i, address.rsplit("/", 1)[1]))
            user = args[0] if args else None
        elif m:
            out.append((i, "frame"))
            user = int(m.group(1))
        else:
            continue
        if ids is not None:
            ids.append((i, user))
    return out


def case_camera_loss(inputs):
    """A live camera ends (the virtual camera with loop=0): the loss reaches receivers
    (the user's leave, then the status) and the log, then frames resume, after a new
    enter event."""
    require_python_osc()
    receiver = RawReceiver()
    d = Daemon(inputs, ["--camera", URI + "&loop=0", "--target", "depthcap@127.0.0.1:%d" % receiver.port])
    try:
        wait_for(lambda: "camera back" in d.text(), "the camera to come back after it ended")
        if "camera lost" not in d.text():
            fail("the loss is not logged")
        receiver.drain(quiet_s=1.0, limit_s=1.5)  # frames after the camera came back
        d.stop_cleanly("SIGTERM after the camera came back")
        receiver.drain(quiet_s=0.3, limit_s=3)
        messages = flat_messages(receiver.datagrams)
        lost = next((i for i, (a, args) in enumerate(messages) if a == "/depthcap/status" and "reconnecting" in args),
                    None)
        if lost is None:
            fail("no status with 'reconnecting' reached the receiver (%d messages)" % len(messages))
        ids = []
        events = user_events(messages, ids)
        before = [e for i, e in events if i < lost]
        after = [e for i, e in events if i > lost]
        ids_before = {u for i, u in ids if i < lost}
        ids_after = {u for i, u in ids if i > lost}
        if ids_before & ids_after:
            fail("the user after the loss has an id of before it: %s and %s" % (ids_before, ids_after))
        if not before or before[-1] != "leave" or "frame" not in before:
            fail("before the loss's status the receiver got %s...%s: the user's leave should close it" % (
                before[:3], before[-3:]))
        if "frame" not in after or after[after.index("frame") - 1:after.index("frame")] != ["enter"]:
            fail("after the loss the receiver got %s...: an enter should come before the first frame" % after[:4])
        if after[-1] != "leave":
            fail("SIGTERM: the last user message is %s, not the leave" % after[-1])
        print("camera loss: %d frames of user %s, leave, status 'reconnecting', enter, %d frames of user %s, "
              "leave at SIGTERM" % (before.count("frame"), sorted(ids_before), after.count("frame"),
                                    sorted(ids_after)))
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def case_recording_end(inputs):
    """camera.repeat = false (the default): after the recording's last frame the daemon
    logs that the recording ended, sends the user's leave and exits 0 by itself, with
    nothing replayed; with camera.repeat = true it plays on."""
    require_python_osc()
    receiver = RawReceiver()
    d = Daemon(inputs, ["--camera", inputs.oni, "--target", "depthcap@127.0.0.1:%d" % receiver.port])
    rc, _ = d.wait(timeout=TIMEOUT)  # the recording lasts 3 s
    if rc != 0 or "the recording ended (camera.repeat = false): stopping" not in d.text():
        fail("the end of the recording: exit %d; log:\n%s" % (rc, d.text()))
    if "camera lost" in d.text() or "camera back" in d.text():
        fail("the recording was taken for a lost camera; log:\n%s" % d.text())
    events = user_events(flat_messages(receiver.drain(quiet_s=0.3, limit_s=3)))
    if "frame" not in [e for _, e in events] or events[-1][1] != "leave":
        fail("the receiver got %s...%s: frames, then the leave" % (events[:3], events[-3:]))
    d = Daemon(inputs, ["--camera", inputs.oni, "--set", "camera.repeat=true"])
    try:
        time.sleep(5)  # past the recording's end
        if d.proc.poll() is not None or "recording ended" in d.text():
            fail("camera.repeat = true stopped at the end; log:\n%s" % d.text())
        d.stop_cleanly("SIGTERM with camera.repeat = true")
    finally:
        if d.proc.poll() is None:
            d.proc.kill()
    print("recording end: exit 0 after %d user messages, the last a leave" % len(events))


def case_leave(inputs):
    """The end of --frames and SIGTERM: every profile's leave reaches the receivers, so
    none keeps a frozen skeleton (TouchDesigner's /p1/present goes to 0)."""
    require_python_osc()
    receivers, _ = deterministic_run(inputs)
    last = {"depthcap": ("/depthcap/user/leave", [1]), "osceleton": ("/lost_user", [1]),
            "touchdesigner": ("/p1/present", [0.0])}
    for p, r in receivers.items():
        messages = flat_messages(r.datagrams)
        if not messages or messages[-1] != last[p]:
            fail("%s: after --frames the last message is %r, not %r" % (p, messages[-1:], last[p]))
        if p == "osceleton":
            # As OSCeleton sent them: plain messages, not bundles.
            plain = [x for x in r.datagrams if not x.startswith(b"#bundle")]
            names = [m[0] for x in plain for m in python_osc_messages([x])[0]]
            if names != ["/new_user", "/new_skel", "/lost_user"]:
                fail("osceleton: the plain messages are %s, expected /new_user, /new_skel, /lost_user" % names)
    # SIGTERM while the live virtual camera streams, to oscdump.
    dump = Oscdump()
    d = Daemon(inputs, ["--camera", URI, "--target", "depthcap@127.0.0.1:%d" % dump.port])
    try:
        wait_for(lambda: sum("/depthcap/user/1/frame" in line for line in dump.lines) >= 5, "frames at oscdump")
        d.stop_cleanly()
    finally:
        if d.proc.poll() is None:
            d.proc.kill()
    lines = [line for line in dump.stop().splitlines() if "/depthcap/user/" in line]
    if not lines or "/depthcap/user/leave i 1" not in lines[-1]:
        fail("SIGTERM: oscdump's last user line is %r, not the leave" % lines[-1:])
    print("leave: every profile after --frames, and the depthcap profile at oscdump after SIGTERM")


# The camera and database of the config files the cases write; each adds its targets.
CONFIG_HEAD = """# written by tests/app/depthcapd/e2e_test.py
[camera]
uri = "%(oni)s"
realtime = false

[database]
path = "%(db)s"
runtime_dir = "%(run)s"
"""

CONFIG = CONFIG_HEAD + """
[[target]]
name = "studio"
profile = "depthcap"
port = %(port1)d
units = "mm"

[[target]]
name = "patch"
profile = "osceleton"
port = %(port2)d
"""


def case_check_config(inputs):
    """--check-config: every problem with its line; exit 1; a good file: exit 0."""
    good = os.path.join(inputs.dir, "good.toml")
    with open(good, "w") as f:
        f.write(CONFIG % {"oni": inputs.oni, "db": inputs.db1, "run": inputs.run_dir, "port1": 9000, "port2": 7110})
    r = subprocess.run([DEPTHCAPD, "--check-config", good], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        fail("a good config: exit %d: %s%s" % (r.returncode, r.stdout, r.stderr))
    bad = os.path.join(inputs.dir, "bad.toml")
    with open(bad, "w") as f:
        f.write("[camera]\nuri = \"depthcap-virtual://synthetic\"\n\n[[target]]\nprot = 9000\n\n"
                "[matching]\nwindow = 0\n")
    r = subprocess.run([DEPTHCAPD, "--check-config", bad], capture_output=True, text=True, timeout=30)
    if r.returncode != 1:
        fail("a bad config: exit %d" % r.returncode)
    for needle in ["bad.toml:5:", "'prot'", "bad.toml:8:", "window"]:
        if needle not in r.stderr:
            fail("--check-config output lacks %r:\n%s" % (needle, r.stderr))
    r = subprocess.run([DEPTHCAPD, "--config", bad], capture_output=True, text=True, timeout=30)
    if r.returncode != 1 or "bad.toml:5:" not in r.stderr:
        fail("depthcapd --config BAD: exit %d, %s" % (r.returncode, r.stderr))


def case_config(inputs):
    """The camera, database, runtime folder and targets from a TOML file, one target
    moved by --set: each target gets the stream in its own profile and units."""
    studio, patch, unused = RawReceiver(), RawReceiver(), RawReceiver()
    path = os.path.join(inputs.dir, "depthcap.toml")
    with open(path, "w") as f:
        f.write(CONFIG % {"oni": inputs.oni, "db": inputs.db1, "run": inputs.run_dir, "port1": unused.port,
                          "port2": patch.port})
    d = Daemon(inputs, ["--config", path, "--set", "target.studio.port=%d" % studio.port, "--deterministic",
                        "--frames", str(FRAMES), "--stats"], shortcuts=False)
    for r in (studio, patch):
        r.drain(quiet_s=1.0, first_s=TIMEOUT)
    unused.drain(quiet_s=1.0)
    rc, out = d.wait()
    if rc != 0:
        fail("depthcapd exit %d:\n%s" % (rc, d.text()))
    if unused.datagrams:
        fail("the overridden port still got %d datagrams" % len(unused.datagrams))
    require_python_osc()
    _, sent, _ = sent_frames(out)
    mm = frame_bundles("depthcap", python_osc_messages(studio.datagrams))
    check_stream("depthcap", mm, sent)
    check_stream("osceleton", frame_bundles("osceleton", python_osc_messages(patch.datagrams)), sent)
    head = mm[0][1]["head"]
    if not 500 < abs(head[2]) < 10000:
        fail("units = \"mm\": the head's depth is %s" % head[2])
    if inputs.identity() != inputs.db_identity(inputs.db1):
        fail("the identity file is not where the config says")


def case_config_reload(inputs):
    """SIGHUP reads the config again: a new database.path is loaded; a config with an
    error is refused and everything stays, the stream too."""
    receiver = RawReceiver()
    path = os.path.join(inputs.dir, "depthcap.toml")

    def write(db, extra=""):
        with open(path + ".tmp", "w") as f:
            f.write((CONFIG % {"oni": URI, "db": db, "run": inputs.run_dir, "port1": receiver.port,
                               "port2": free_port()}).replace("realtime = false\n", "") + extra)
        os.replace(path + ".tmp", path)

    write(inputs.db1)
    d = Daemon(inputs, ["--config", path], shortcuts=False)
    try:
        first, second = inputs.db_identity(inputs.db1), inputs.db_identity(inputs.db2)
        wait_for(lambda: os.path.exists(os.path.join(inputs.run_dir, "database.identity")) and
                 inputs.identity() == first, "the first identity")
        write(inputs.db2)
        d.signal(signal.SIGHUP)
        wait_for(lambda: inputs.identity() == second, "the identity of the database the new config names")
        write(inputs.db1, "\n[matching]\nwindow = 0\n")
        d.signal(signal.SIGHUP)
        wait_for(lambda: REFUSED in d.text(), "the refused config in the log")
        if REFUSED + second + "): " + path + ":" not in d.text():
            fail("a refused config is not logged as one, with the identity kept and its file:\n" + d.text())
        if "window" not in d.text() or inputs.identity() != second:
            fail("a refused config: identity %s, log:\n%s" % (inputs.identity(), d.text()))
        before = len(receiver.drain(quiet_s=0.1, limit_s=0.5))
        if len(receiver.drain(quiet_s=0.1, limit_s=1)) <= before:
            fail("the stream stopped after a refused config")
        d.stop_cleanly()
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


OPTIONS_CONFIG = CONFIG_HEAD + """
[output]
heartbeat_hz = 10

[[target]]
name = "reference"
port = %(reference)d

[[target]]
name = "flipped"
port = %(flipped)d
mirror = true
bundles = false
heartbeat = false

[[target]]
name = "small"
profile = "touchdesigner"
port = %(small)d
max_datagram = 600
"""


def plain_frames(messages):
    """[(frame number, {joint: [x, y, z, confidence]})] of a depthcap stream of plain
    messages: a frame's joints follow its /depthcap/user/1/frame message."""
    frames = []
    for address, args in messages:
        if address == "/depthcap/user/1/frame":
            frames.append((int(args[0]), {}))
        m = DEPTHCAP_JOINT.match(address)
        if m and frames:
            frames[-1][1][m.group(1)] = [float(a) for a in args[0:4]]
    return frames


def case_target_options(inputs):
    """Per-target keys from a config file: mirror (X flipped, names the person's own),
    bundles = false (plain messages only), heartbeat = false, max_datagram."""
    require_python_osc()
    receivers = {name: RawReceiver() for name in ("reference", "flipped", "small")}
    path = os.path.join(inputs.dir, "options.toml")
    with open(path, "w") as f:
        f.write(OPTIONS_CONFIG % dict({"oni": inputs.oni, "db": inputs.db1, "run": inputs.run_dir},
                                      **{n: r.port for n, r in receivers.items()}))
    d = Daemon(inputs, ["--config", path, "--deterministic", "--frames", str(FRAMES), "--stats"], shortcuts=False)
    # All at once: plain messages are many small datagrams, more than a socket buffers
    # while another receiver is being read.
    readers = [threading.Thread(target=r.drain, kwargs={"quiet_s": 1.0}) for r in receivers.values()]
    for t in readers:
        t.start()
    for t in readers:
        t.join()
    rc, out = d.wait()
    if rc != 0:
        fail("depthcapd exit %d:\n%s" % (rc, d.text()))
    _, sent, _ = sent_frames(out)
    reference = frame_bundles("depthcap", python_osc_messages(receivers["reference"].datagrams))
    check_stream("depthcap", reference, sent)
    flipped_datagrams = receivers["flipped"].datagrams
    bundled = [x for x in flipped_datagrams if x.startswith(b"#bundle")]
    if bundled:
        fail("bundles = false: %d of %d datagrams are bundles" % (len(bundled), len(flipped_datagrams)))
    messages = flat_messages(flipped_datagrams)
    if any(a.startswith("/depthcap/status") for a, _ in messages):
        fail("heartbeat = false: the target got a status message")
    if not any(a.startswith("/depthcap/status") for a, _ in flat_messages(receivers["reference"].datagrams)):
        fail("the reference target got no status message (heartbeat_hz = 10)")
    flipped = plain_frames(messages)
    check_stream("depthcap", flipped, sent)
    for (n, a), (_, b) in zip(reference, flipped):
        for joint in JOINTS:
            x, y, z, c = a[joint]
            if b[joint] != [-x, y, z, c]:
                fail("mirror: frame %d %s is %s, the reference %s: expected X flipped, the same joint" % (
                    n, joint, b[joint], a[joint]))
    small = receivers["small"].datagrams
    if any(len(x) >= 600 for x in small):
        fail("max_datagram = 600: a datagram of %d bytes" % max(len(x) for x in small))
    check_stream("touchdesigner", frame_bundles("touchdesigner", python_osc_messages(small)), sent)
    if len(small) < 3 * sent:
        fail("max_datagram = 600: %d datagrams for %d frames (at least 3 each expected)" % (len(small), sent))
    print("target options: mirror, bundles = false and heartbeat = false on one target, max_datagram on another")


def case_users(inputs):
    """One person: user 1 in every profile, the heartbeat counting it (users present,
    then dropped detections, at the end), and the same datagrams with max_users 1 as
    with the default 4 (the tracker's capacity changes nothing for one person)."""
    require_python_osc()
    runs = {}
    for max_users in ("1", "4"):
        receivers, _ = deterministic_run(inputs, ["--set", "matching.max_users=" + max_users], first_s=TIMEOUT)
        runs[max_users] = {p: r.datagrams for p, r in receivers.items()}
    for p in PROFILES:
        if runs["1"][p] != runs["4"][p]:
            fail("%s: max_users 1 and 4 sent different datagrams for one person" % p)
    messages = {p: flat_messages(d) for p, d in runs["4"].items()}
    ids = set()
    for address, args in messages["depthcap"]:
        if address.startswith("/depthcap/user/") and address.split("/")[3] not in ("enter", "leave"):
            ids.add(int(address.split("/")[3]))
        elif address in ("/depthcap/user/enter", "/depthcap/user/leave"):
            ids.add(args[0])
    for address, args in messages["osceleton"]:
        if address == "/joint":
            ids.add(args[1])
        elif address in ("/new_user", "/new_skel", "/lost_user", "/depthcap/frame"):
            ids.add(args[0])
    for address, _ in messages["touchdesigner"]:
        if address.startswith("/p") and address[2:3].isdigit():
            ids.add(int(address[2:].split("/")[0]))
    if ids != {1}:
        fail("one person, but user ids %r" % sorted(ids))
    for p in ("depthcap", "osceleton"):
        beats = [args for address, args in messages[p] if address == "/depthcap/status"]
        if not beats or any(len(b) != 9 for b in beats):
            fail("%s: heartbeats %r, expected 9 values each" % (p, beats[:2]))
        users = [b[7] for b in beats]
        entered = next(i for i, (a, _) in enumerate(messages[p]) if a in ("/depthcap/user/enter", "/new_user"))
        before = sum(1 for a, _ in messages[p][:entered] if a == "/depthcap/status")
        if set(users[:before]) - {0} or set(users[before:]) != {1} or any(b[8] != 0 for b in beats):
            fail("%s: users %r, dropped %r (enter after %d heartbeats)" % (p, users, [b[8] for b in beats], before))
    td = [(a, args[0]) for a, args in messages["touchdesigner"] if a.startswith("/depthcap/status/")]
    names = [a for a, _ in td[:10]]
    if names[-2:] != ["/depthcap/status/users", "/depthcap/status/dropped_detections"]:
        fail("touchdesigner heartbeat %r" % names)
    print("one person: user 1 in every profile; %d heartbeats count it; max_users 1 and 4 send the same bytes" %
          len([1 for a, _ in messages["depthcap"] if a == "/depthcap/status"]))


PEOPLE_URI = "depthcap-virtual://synthetic?people=3"  # the mixed scene: a crossing and a passing
PEOPLE_FRAMES = 90  # 3 s: the third person comes out from behind the others


def torso_tracks(messages):
    """{user id: [(x, z) of its torso, frame by frame]} from the depthcap profile."""
    tracks = {}
    for address, args in messages:
        m = re.match(r"^/depthcap/user/(\d+)/joint/torso$", address)
        if m:
            tracks.setdefault(int(m.group(1)), []).append((args[0], args[2]))
    return tracks


def people_run(inputs, uri, frames, extra=()):
    """depthcapd --deterministic on `frames` frames of `uri` (recorded first), sending
    every profile to python-osc receivers and the depthcap profile to oscdump: the
    messages per profile, what oscdump printed, and the daemon's log."""
    require_python_osc()
    oni = os.path.join(inputs.dir, "people-%d.oni" % time.monotonic_ns())
    run([DEPTHCAP, "record", uri, oni, "--frames", str(frames)])
    receivers = {p: RawReceiver() for p in PROFILES}
    dump = Oscdump()
    args = ["--camera", oni, "--deterministic", "--frames", str(frames)] + list(extra)
    for p, r in receivers.items():
        args += ["--target", "%s@127.0.0.1:%d" % (p, r.port)]
    args += ["--target", "depthcap@127.0.0.1:%d" % dump.port]
    d = Daemon(inputs, args)

    def drain_all(**kw):
        # Three users' frames overflow a socket's buffer while another is read: all at once.
        readers = [threading.Thread(target=r.drain, kwargs=kw) for r in receivers.values()]
        for t in readers:
            t.start()
        for t in readers:
            t.join()

    drain_all(quiet_s=1.0, first_s=TIMEOUT)
    rc, _ = d.wait()
    if rc != 0:
        fail("depthcapd exit %d" % rc)
    drain_all(quiet_s=0.3)  # what came after a pause of the daemon on a loaded machine
    return {p: flat_messages(r.datagrams) for p, r in receivers.items()}, dump.stop(), d.text()


def check_three_people(messages, dumped_text, min_frames):
    """Users 1, 2 and 3 in every profile, each in at least `min_frames` frames, whose
    ids stay put (each user's torso keeps its depth, and the three keep apart), and a
    heartbeat that counts them; a summary line."""
    entered = [args[0] for address, args in messages["depthcap"] if address == "/depthcap/user/enter"]
    if sorted(entered) != [1, 2, 3]:
        fail("depthcap: users entered %r, expected 1, 2, 3 once each" % entered)
    tracks = torso_tracks(messages["depthcap"])
    # The three stand at different depths (0.7 m apart): an id passed to another person
    # would jump in depth. (Sideways, a partly hidden person's torso may jump: its
    # skeleton comes from what is seen of it.)
    for user, track in sorted(tracks.items()):
        steps = [abs(b[1] - a[1]) for a, b in zip(track, track[1:])]
        if len(track) < min_frames or max(steps) > 0.35:
            fail("user %d: %d frames, largest torso depth step %.2f m (an id that jumped between people)" %
                 (user, len(track), max(steps)))
    mean_z = sorted(sum(z for _, z in t) / len(t) for t in tracks.values())
    if len(mean_z) != 3 or min(b - a for a, b in zip(mean_z, mean_z[1:])) < 0.2:
        fail("the users' mean depths %r: not three people apart" % mean_z)
    osceleton = {args[1] for address, args in messages["osceleton"] if address == "/joint"}
    new_users = sorted(args[0] for address, args in messages["osceleton"] if address == "/new_user")
    if osceleton != {1, 2, 3} or new_users != [1, 2, 3]:
        fail("osceleton: /joint users %r, /new_user %r" % (sorted(osceleton), new_users))
    td = {int(a[2:].split("/")[0]) for a, _ in messages["touchdesigner"] if re.match(r"^/p\d+/torso:tx$", a)}
    if td != {1, 2, 3}:
        fail("touchdesigner: /pN/torso for N in %r" % sorted(td))
    counts = [args[7] for address, args in messages["depthcap"] if address == "/depthcap/status"]
    if not counts or max(counts) != 3:
        fail("heartbeats counted users %r, never 3" % counts)
    dumped = {m.group(1) for m in re.finditer(r"/depthcap/user/(\d+)/frame ", dumped_text)}
    if dumped != {"1", "2", "3"}:
        fail("oscdump saw frames of users %r" % sorted(dumped))
    return "users 1, 2, 3 in every profile (frames %s), ids steady, heartbeat up to %d" % (
        {u: len(t) for u, t in sorted(tracks.items())}, max(counts))


def case_people(inputs):
    """Three synthetic performers (people=3): three users in every profile, to oscdump
    and python-osc, whose ids stay put, and a heartbeat that counts them."""
    messages, dumped, _ = people_run(inputs, PEOPLE_URI, PEOPLE_FRAMES)
    print("three people: " + check_three_people(messages, dumped, PEOPLE_FRAMES // 4))


LEARNED_ROOM_URI = PEOPLE_URI + "&empty=1"  # the room alone for 30 frames, then the scene
LEARNED_ROOM_FRAMES = 30 + PEOPLE_FRAMES


def case_learned_room(inputs):
    """[camera] learn_room_frames on a camera that starts in an empty room: the daemon
    says it learns the room, then sends the three people who come in, as without it."""
    messages, dumped, log = people_run(inputs, LEARNED_ROOM_URI, LEARNED_ROOM_FRAMES,
                                       ["--set", "camera.learn_room_frames=20"])
    if "learning the empty room from the first 20 frames" not in log:
        fail("no word of the room being learned in the log:\n" + log[-2000:])
    # Nobody is taken for the room: each is a user in (nearly) every frame of the scene.
    print("the learned room, three people: " + check_three_people(messages, dumped, PEOPLE_FRAMES - 10))


CASES = {
    "check_config": (case_check_config, True),
    "config_reload": (case_config_reload, True),
    "config": (case_config, True),
    "help": (case_help, False),
    "oscdump": (case_oscdump, True),
    "python_osc": (case_python_osc, True),
    "replay": (case_replay, True),
    "reload": (case_reload, True),
    "identity": (case_identity, True),
    "notify": (case_notify, True),
    "camera_later": (case_camera_later, True),
    "camera_loss": (case_camera_loss, True),
    "recording_end": (case_recording_end, True),
    "leave": (case_leave, True),
    "target_options": (case_target_options, True),
    "joint_model": (case_joint_model, True),
    "users": (case_users, True),
    "people": (case_people, True),
    "learned_room": (case_learned_room, True),
}
NEEDS_PYTHON_OSC = ("python_osc", "config", "camera_loss", "recording_end", "camera_later", "leave", "target_options", "users",
                    "people", "learned_room")


def case_inputs(name, streams):
    """What case `name` runs on: python-osc made sure of first where it needs it (that
    may re-run this script, so before any input is made), then the inputs if the case
    takes streams (None if not)."""
    if name in NEEDS_PYTHON_OSC:
        require_python_osc()
    return Inputs() if streams else None


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--inputs":
        try:
            make_inputs(sys.argv[2])
        except AssertionError as e:
            print("FAILED: %s" % e)
            return 1
        print("inputs made in %s" % sys.argv[2])
        return 0
    if len(sys.argv) != 2 or sys.argv[1] not in CASES:
        print("usage: e2e_test.py --inputs DIR | " + "|".join(CASES))
        return 2
    if UNDER_EMULATOR:
        print("SKIPPED: the daemon's end-to-end tests start depthcapd and depthcap directly, not through "
              "the emulator; they run natively")
        return 77
    case, streams = CASES[sys.argv[1]]
    return run_case(case, lambda: case_inputs(sys.argv[1], streams))


if __name__ == "__main__":
    sys.exit(main())
