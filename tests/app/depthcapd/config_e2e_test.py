#!/usr/bin/env python3
"""depthcapd's config end to end: hostile config files (too deep, too big, non-ASCII
keys, invalid UTF-8) at start-up, under --check-config and over a running daemon's
config with SIGHUP; --set on a --target target. Receivers on 127.0.0.1 only.

  config_e2e_test.py CASE     (exit 0 pass, 1 fail, 77 skipped with the reason)

Environment as e2e_test.py beside it (whose inputs, daemon and receivers it uses).
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile

import e2e_test as e2e  # beside this file

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
import case_script  # noqa: E402


def hostile_files(dir):
    """{name: (bytes, fragment the refusal must hold)}."""
    return {
        "deep.toml": (("." .join(["a"] * 150000) + " = 1\n").encode(), "deep.toml: is 65537 bytes or more"),
        "long.toml": (("." .join(["a"] * 30000) + " = 1\n").encode(), "long.toml:1: this line is 60003 bytes"),
        "nested.toml": (b"x = 1\na = " + b"[\n" * 20000 + b"\n", "nested.toml:9: a value nests deeper than 8"),
        "targets.toml": (b"[[target]]\n" * 1000000, "targets.toml: is 65537 bytes or more"),
        "unicode.toml": (b"a\xc3\x80 = 1\n", "unicode.toml:1: a bare key holds the non-ASCII character U+00C0"),
        "utf8.toml": (b"[camera]\nuri = \"\xff\"\n", "utf8.toml:2: is not valid UTF-8 (byte 0xFF"),
    }


def write(path, data):
    with open(path + ".tmp", "wb") as f:
        f.write(data)
    os.replace(path + ".tmp", path)


def case_check_config(inputs):
    """Every hostile file: exit 1 (not a signal) with its file, line and limit."""
    for name, (data, fragment) in hostile_files(inputs.dir).items():
        path = os.path.join(inputs.dir, name)
        write(path, data)
        for argv in ([e2e.DEPTHCAPD, "--check-config", path], [e2e.DEPTHCAPD, "--config", path]):
            r = subprocess.run(argv, capture_output=True, text=True, timeout=60, errors="replace")
            if r.returncode != 1 or os.path.join(inputs.dir, fragment) not in r.stderr:
                e2e.fail("%s: exit %d, expected 1 and %r in:\n%s" % (" ".join(argv[1:2] + [name]), r.returncode,
                                                                       fragment, r.stderr[:2000]))


def case_reload(inputs):
    """Each hostile file renamed over a running daemon's config, then SIGHUP: refused,
    the daemon and its stream go on; a good config afterwards is taken."""
    receiver = e2e.RawReceiver()
    path = os.path.join(inputs.dir, "depthcap.toml")
    good = (e2e.CONFIG % {"oni": e2e.URI, "db": inputs.db1, "run": inputs.run_dir, "port1": receiver.port,
                          "port2": e2e.free_port()}).replace("realtime = false\n", "")
    write(path, good.encode())
    d = e2e.Daemon(inputs, ["--config", path], shortcuts=False)
    try:
        first = inputs.db_identity(inputs.db1)
        e2e.wait_for(lambda: os.path.exists(os.path.join(inputs.run_dir, "database.identity")) and
                     inputs.identity() == first, "the first identity")
        for name, (data, fragment) in hostile_files(inputs.dir).items():
            write(path, data)
            refusals = d.text().count(e2e.REFUSED)
            d.signal(signal.SIGHUP)
            e2e.wait_for(lambda: d.text().count(e2e.REFUSED) > refusals or d.proc.poll() is not None,
                         "the refusal of %s" % name)
            if d.proc.poll() is not None:
                e2e.fail("SIGHUP with %s: depthcapd exited (%d); log:\n%s" % (name, d.proc.returncode, d.text()[-3000:]))
            if fragment.split(":", 1)[1] not in d.text():
                e2e.fail("SIGHUP with %s: the log lacks %r:\n%s" % (name, fragment, d.text()[-3000:]))
            before = len(receiver.drain(quiet_s=0.1, limit_s=0.5))
            if len(receiver.drain(quiet_s=2.0, limit_s=3)) <= before:  # a loaded machine may pause it
                e2e.fail("the stream stopped after SIGHUP with %s; log:\n%s" % (name, d.text()[-3000:]))
        write(path, good.replace(inputs.db1, inputs.db2).encode())
        d.signal(signal.SIGHUP)
        second = inputs.db_identity(inputs.db2)
        e2e.wait_for(lambda: inputs.identity() == second, "the good config after the hostile ones")
        d.signal(signal.SIGTERM)
        rc, _ = d.wait(timeout=15)
        if rc != 0:
            e2e.fail("SIGTERM: exit %d" % rc)
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def case_fifo(inputs):
    """A FIFO as the config: --check-config and --config refuse it at once (exit 1,
    "is not a regular file"); over a running daemon's config, SIGHUP refuses it, a
    second SIGHUP is not "ignored" (no reload hangs on it) and SIGTERM stops it."""
    fifo = os.path.join(inputs.dir, "fifo.toml")
    os.mkfifo(fifo)
    for argv in ([e2e.DEPTHCAPD, "--check-config", fifo], [e2e.DEPTHCAPD, "--config", fifo]):
        try:
            r = subprocess.run(argv, capture_output=True, text=True, timeout=10)
        except subprocess.TimeoutExpired:
            e2e.fail("%s on a FIFO: still running after 10 s" % argv[1])
        if r.returncode != 1 or fifo + ": is not a regular file (a FIFO)" not in r.stderr:
            e2e.fail("%s on a FIFO: exit %d: %s" % (argv[1], r.returncode, r.stderr))
    receiver = e2e.RawReceiver()
    path = os.path.join(inputs.dir, "live.toml")
    write(path, (e2e.CONFIG % {"oni": e2e.URI, "db": inputs.db1, "run": inputs.run_dir, "port1": receiver.port,
                               "port2": e2e.free_port()}).replace("realtime = false\n", "").encode())
    d = e2e.Daemon(inputs, ["--config", path], shortcuts=False)
    try:
        e2e.wait_for(lambda: os.path.exists(os.path.join(inputs.run_dir, "database.identity")), "the identity")
        os.remove(path)
        os.mkfifo(path)
        for n in (1, 2):
            d.signal(signal.SIGHUP)
            e2e.wait_for(lambda: d.text().count("is not a regular file (a FIFO)") >= n or d.proc.poll() is not None,
                         "refusal %d of the FIFO" % n, limit_s=20)
        if "ignored" in d.text():
            e2e.fail("a reload was left running on the FIFO; log:\n%s" % d.text()[-3000:])
        d.stop_cleanly("SIGTERM after the FIFO")
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


DOCUMENTED_IN = ("docs/service.md", "docs/daemon.md", "systemd/depthcap.toml", "README.md")


def documented_checks():
    """Every `depthcapd --check-config ...` command the docs and the shipped config
    show: {argument text after "depthcapd": file it is shown in}."""
    found = {}
    for rel in DOCUMENTED_IN:
        with open(os.path.join(os.environ["DEPTHCAP_SOURCE_DIR"], rel)) as f:
            for m in re.finditer(r"depthcapd (--check-config[^`|\n#),;]*)", f.read()):
                found.setdefault(m.group(1).strip(), rel)
    if len(found) < 3:
        e2e.fail("only %d --check-config spellings found in %s" % (len(found), ", ".join(DOCUMENTED_IN)))
    return found


def case_check_spellings(inputs):
    """Each documented spelling of the check, FILE (or the default path) replaced by a
    good file: exit 0, "ok"; by a bad one: exit 1 with its line. The bare
    --check-config checks the default file (when it is absent here, as built-in
    defaults: exit 0). Also --check-config=FILE, --config FILE --check-config, and
    two different files refused as a bad command line (2)."""
    good, bad = os.path.join(inputs.dir, "good.toml"), os.path.join(inputs.dir, "bad.toml")
    write(good, b"[matching]\nwindow = 4\n")
    write(bad, b"[matching]\nwindow = 0\n")
    spellings = set(documented_checks()) | {"--check-config=FILE", "--config FILE --check-config"}
    for spelling in sorted(spellings):
        words = spelling.split()
        if not any("FILE" in w or w.endswith(".toml") for w in words):
            if os.path.exists("/etc/depthcap/depthcap.toml"):
                continue  # this machine's own file: not ours to judge
            r = subprocess.run([e2e.DEPTHCAPD] + words, capture_output=True, text=True, timeout=30)
            if r.returncode != 0 or "no such file: depthcapd starts with the built-in defaults" not in r.stdout:
                e2e.fail("depthcapd %s: exit %d: %s%s" % (spelling, r.returncode, r.stdout, r.stderr))
            continue
        for path, rc, needle in ((good, 0, good + ": ok"), (bad, 1, bad + ":2: matching.window")):
            argv = [e2e.DEPTHCAPD] + [re.sub(r"FILE|/etc/depthcap/depthcap\.toml", path, w) for w in words]
            r = subprocess.run(argv, capture_output=True, text=True, timeout=30)
            if r.returncode != rc or needle not in r.stdout + r.stderr:
                e2e.fail("%s: exit %d (expected %d and %r): %s%s" % (" ".join(argv), r.returncode, rc, needle,
                                                                      r.stdout, r.stderr))
    r = subprocess.run([e2e.DEPTHCAPD, "--check-config", good, "--config", bad], capture_output=True, text=True,
                       timeout=30)
    if r.returncode != 2 or "name two files" not in r.stderr:
        e2e.fail("--check-config GOOD --config BAD: exit %d: %s" % (r.returncode, r.stderr))
    # The command line's options are checked with the file, as a start applies them.
    shortcut = ["--database", os.path.join(inputs.dir, "x.db"), "--set", "camera.repeat=yes"]
    for extra, needle in ((["--set", "matching.window=0"], "matching.window must be between 1 and 64, not 0"),
                          (shortcut, "camera.repeat must be")):
        r = subprocess.run([e2e.DEPTHCAPD, "--check-config", good] + extra, capture_output=True, text=True, timeout=30)
        if r.returncode != 1 or needle not in r.stderr:
            e2e.fail("--check-config GOOD %s: exit %d: %s%s" % (" ".join(extra), r.returncode, r.stdout, r.stderr))
    r = subprocess.run([e2e.DEPTHCAPD, "--check-config", good, "--set", "matching.window=12"], capture_output=True,
                       text=True, timeout=30)
    if r.returncode != 0 or "with the command line's options" not in r.stdout:
        e2e.fail("--check-config GOOD --set matching.window=12: exit %d: %s%s" % (r.returncode, r.stdout, r.stderr))


def case_target_hosts(inputs):
    """Targets the sender refuses are refused by --check-config with file:line (a port
    in host, IPv6, a dotted number out of range, an interface name); one only a start
    can refuse (an interface address not on this machine) names the file and target."""
    for host, extra, needle in (("127.0.0.1:9000", "", "holds a port: give the host alone and the port as port = 9000"),
                                ("::1", "", "is an IPv6 address"),
                                ("256.1.1.1", "", "is not an IPv4 address"),
                                ("127.0.0.1", 'multicast_interface = "nosuchif0"\n', "must be the IPv4 address of the interface")):
        path = os.path.join(inputs.dir, "hosts.toml")
        write(path, ('[[target]]\nhost = "%s"\n%s' % (host, extra)).encode())
        r = subprocess.run([e2e.DEPTHCAPD, "--check-config", path], capture_output=True, text=True, timeout=30)
        line = 3 if extra else 2
        if r.returncode != 1 or "%s:%d: target.0." % (path, line) not in r.stderr or needle not in r.stderr:
            e2e.fail("--check-config with host %r %s: exit %d: %s%s" % (host, extra, r.returncode, r.stdout, r.stderr))
    path = os.path.join(inputs.dir, "group.toml")
    write(path, b'[[target]]\nname = "wall"\nhost = "239.0.0.1"\nmulticast_interface = "192.0.2.1"\n')
    r = subprocess.run([e2e.DEPTHCAPD, "--check-config", path], capture_output=True, text=True, timeout=30)
    if r.returncode != 0:
        e2e.fail("--check-config of a group with an interface address: exit %d: %s" % (r.returncode, r.stderr))
    argv = [e2e.DEPTHCAPD, "--config", path, "--database", os.path.join(inputs.dir, "none.db"),
            "--runtime-dir", os.path.join(inputs.dir, "run"), "--camera", e2e.URI]
    r = subprocess.run(argv, capture_output=True, text=True, timeout=30)
    if r.returncode != 1 or "config %s and the command line: target wall: " % path not in r.stderr:
        e2e.fail("start with an interface address not here: exit %d: %s" % (r.returncode, r.stderr))


def head_z(inputs, extra):
    """The head's z in the first frame an OSCeleton --target gets, with `extra` arguments."""
    receiver = e2e.RawReceiver()
    args = ["--camera", inputs.oni, "--deterministic", "--frames", str(e2e.FRAMES),
            "--target", "osceleton@127.0.0.1:%d" % receiver.port] + extra
    d = e2e.Daemon(inputs, args)
    receiver.drain(quiet_s=1.0)
    rc, _ = d.wait()
    if rc != 0:
        e2e.fail("depthcapd %s: exit %d:\n%s" % (" ".join(extra), rc, d.text()))
    frames = e2e.frame_bundles("osceleton", e2e.python_osc_messages(receiver.datagrams))
    heads = [joints["head"] for _, joints in frames if "head" in joints]
    if not heads:
        e2e.fail("depthcapd %s: no head in %d frames" % (" ".join(extra), len(frames)))
    return heads[0][2]


def case_target_set(inputs):
    """--set target.0.units=m changes the --target target's units: an osceleton
    target sends OSCeleton's normalised units by default, and normalised
    z = Z[mm] x 7.8125 / 10000 = Z[m] x 0.78125 (docs/osc.md)."""
    e2e.require_python_osc()
    metres = head_z(inputs, ["--set", "target.0.units=m"])
    normalised = head_z(inputs, [])
    if not 1.0 < metres < 9.0 or abs(normalised - metres * 0.78125) > 1e-4:
        e2e.fail("head z: %.6f with units=m, %.6f by default (expected %.6f, normalised)" %
                 (metres, normalised, metres * 0.78125))

BAD_URIS = (("depthcap-virtual://nosuchsource", "unknown kind 'nosuchsource'"),
            ("depthcap-virtual://synthetic?bogus=1", "unknown option 'bogus'"),
            ("depthcap-virtual://synthetic?motion=nosuch", "unknown motion 'nosuch'"),
            ("depthcap-virtual://synthetic?distance=abc", "distance=abc: expected a number"))


def refused_start(argv, needle, what):
    """depthcapd `argv` must exit 1 at once with camera.uri and `needle` on stderr."""
    try:
        r = subprocess.run([e2e.DEPTHCAPD] + argv, capture_output=True, text=True, timeout=30)
    except subprocess.TimeoutExpired:
        e2e.fail("%s: still running after 30 s (waiting for a camera that cannot be?)" % what)
    if r.returncode != 1 or needle not in r.stderr or "waiting for camera" in r.stderr:
        e2e.fail("%s: exit %d, expected 1 and %r: %s%s" % (what, r.returncode, needle, r.stdout, r.stderr))


def case_camera_uri(inputs):
    """A malformed virtual-camera URI is a bad config, not a camera still to come:
    --camera and the file's camera.uri exit 1 at start naming camera.uri,
    --check-config says so, SIGHUP with it is refused and the old config kept. A
    --camera over 255 bytes is refused as --set camera.uri= is. A well-formed URI
    whose file is missing is waited for (a USB stick may bring it)."""
    base = ["--database", os.path.join(inputs.dir, "none.db"), "--runtime-dir", os.path.join(inputs.dir, "run")]
    path = os.path.join(inputs.dir, "uri.toml")
    for uri, needle in BAD_URIS:
        refused_start(base + ["--camera", uri], "camera.uri: " + uri + ": " + needle, "--camera " + uri)
        write(path, ('[camera]\nuri = "%s"\n' % uri).encode())
        refused_start(base + ["--config", path], "camera.uri: " + uri + ": " + needle, "camera.uri = " + uri)
        r = subprocess.run([e2e.DEPTHCAPD, "--check-config", path], capture_output=True, text=True, timeout=30)
        if r.returncode != 1 or "camera.uri: " + uri + ": " + needle not in r.stderr:
            e2e.fail("--check-config with uri %s: exit %d: %s%s" % (uri, r.returncode, r.stdout, r.stderr))
    long_uri = "/" + "x" * 251 + ".oni"
    refused_start(base + ["--camera", long_uri], "--camera: camera.uri must be at most 255 bytes long, not 256",
                  "--camera of 256 bytes")
    missing = "depthcap-virtual://bvh?file=%s" % os.path.join(inputs.dir, "later.bvh")
    d = e2e.Daemon(inputs, ["--camera", missing, "--target", "depthcap@127.0.0.1:%d" % e2e.free_port()])
    try:
        e2e.wait_for(lambda: "waiting for camera" in d.text() or d.proc.poll() is not None, "the wait for " + missing)
        if d.proc.poll() is not None:
            e2e.fail("%s: exited (%d) instead of waiting:\n%s" % (missing, d.proc.returncode, d.text()))
        d.stop_cleanly("SIGTERM while waiting for a missing file")
    finally:
        if d.proc.poll() is None:
            d.proc.kill()
    receiver = e2e.RawReceiver()
    live = os.path.join(inputs.dir, "live.toml")
    config = (e2e.CONFIG % {"oni": "%(uri)s", "db": inputs.db1, "run": inputs.run_dir, "port1": receiver.port,
                            "port2": e2e.free_port()}).replace("realtime = false\n", "")
    write(live, (config % {"uri": e2e.URI}).encode())
    d = e2e.Daemon(inputs, ["--config", live], shortcuts=False)
    try:
        e2e.wait_for(lambda: "camera open" in d.text(), "the camera")
        uri, needle = BAD_URIS[0]
        write(live, (config % {"uri": uri}).encode())
        d.signal(signal.SIGHUP)
        e2e.wait_for(lambda: needle in d.text() or d.proc.poll() is not None, "the refusal of " + uri)
        if d.proc.poll() is not None or e2e.REFUSED not in d.text():
            e2e.fail("SIGHUP with uri %s: not refused as a config; log:\n%s" % (uri, d.text()[-3000:]))
        before = len(receiver.drain(quiet_s=0.1, limit_s=0.5))
        if len(receiver.drain(quiet_s=2.0, limit_s=3)) <= before:
            e2e.fail("the stream stopped after SIGHUP with %s; log:\n%s" % (uri, d.text()[-3000:]))
        d.stop_cleanly("SIGTERM after the refused URI")
    finally:
        if d.proc.poll() is None:
            d.proc.kill()


def case_shortcut_paths(inputs):
    """--camera (an .oni), --database and --runtime-dir take a relative path from the
    working directory (made absolute at start: the log names the absolute database and
    the identity is written there); an empty --runtime-dir is refused at start (exit
    1, naming the option) and by --check-config, not found later by a failed write."""
    argv = [e2e.DEPTHCAPD, "--camera", "squat.oni", "--database", "db1.db", "--runtime-dir", "relrun",
            "--deterministic", "--frames", "5", "--target", "depthcap@127.0.0.1:%d" % e2e.free_port()]
    r = subprocess.run(argv, cwd=inputs.dir, capture_output=True, text=True, timeout=60)
    if r.returncode != 0 or "database %s: identity" % inputs.db1 not in r.stderr:
        e2e.fail("relative shortcut paths: exit %d:\n%s" % (r.returncode, r.stderr))
    if not os.path.exists(os.path.join(inputs.dir, "relrun", "database.identity")):
        e2e.fail("no database.identity in the working directory's relrun/:\n%s" % r.stderr)
    needle = "--runtime-dir: database.runtime_dir must not be empty"
    for extra in ([], ["--check-config"]):
        argv = [e2e.DEPTHCAPD, "--camera", e2e.URI, "--database", inputs.db1, "--runtime-dir", ""] + extra
        r = subprocess.run(argv, cwd=inputs.dir, capture_output=True, text=True, timeout=30)
        if r.returncode != 1 or needle not in r.stderr or "I/O error" in r.stderr:
            e2e.fail("--runtime-dir '' %s: exit %d: %s%s" % (" ".join(extra), r.returncode, r.stdout, r.stderr))


class Folder:
    """A temp folder only (check_config needs no database or recording)."""

    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="depthcapd-config-e2e-")

    def cleanup(self):
        shutil.rmtree(self.dir, ignore_errors=True)


CASES = {"check_config": case_check_config, "reload": case_reload, "target_set": case_target_set,
         "fifo": case_fifo, "check_spellings": case_check_spellings,
         "target_hosts": case_target_hosts, "camera_uri": case_camera_uri,
         "shortcut_paths": case_shortcut_paths}


def case_inputs(name):
    """What case `name` runs on: a folder of its own for check_config, else the shared
    inputs; python-osc made sure of first for target_set (that may re-run this script,
    so before any input is made)."""
    if name == "target_set":
        e2e.require_python_osc()
    return e2e.Inputs() if name not in ("check_config", "check_spellings", "target_hosts") else Folder()


def main():
    name = case_script.chosen_case(CASES)
    if name is None:
        return 2
    if e2e.UNDER_EMULATOR:
        print("SKIPPED: these start depthcapd directly, not through the emulator; they run natively")
        return 77
    return case_script.run_case(CASES[name], lambda: case_inputs(name))


if __name__ == "__main__":
    sys.exit(main())
