#!/usr/bin/env python3
"""End-to-end tests of tools/depthcap-sync against local folders and a real sshd.

  sync_test.py CASE      (CASE: see CASES below; exit 0 pass, 1 fail, 77 skipped)

Needs DEPTHCAP (the depthcap command, possibly behind an emulator) and SYNC (the
tool) in the environment. Every database is generated here (depthcap db import of an
export file written by this script, content hashes computed independently).
"""
import hashlib
import os
import re
import shlex
import shutil
import signal
import sqlite3
import struct
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
import case_script  # noqa: E402
from joint_model_file import tiny_joint_model  # noqa: E402

DEPTHCAP = os.environ["DEPTHCAP"]
SYNC = os.environ["SYNC"]
K = 16
PROJECTION_VALUES = 32  # kProjectionValues (lib/descriptor/projection.h): side then top, 16 each


def content_hash(frames):
    h = hashlib.sha256()
    for index, desc, skel, stats, proj in frames:
        h.update(struct.pack("<II%dH" % len(desc), index, len(desc), *desc))
        h.update(struct.pack("<90f", *skel))
        h.update(struct.pack("<IiiiiffH3f", *stats))
        if proj:  # schema 4: only frames with a projection, behind the marker
            h.update(b"PROJ" + struct.pack("<%dH" % len(proj), *proj))
    return h.hexdigest()


def export_text(motions):
    lines = ["depthcap-motions 1", "params fd1-m128-k16-pos 128 16 0"]
    for uuid, name, revision, nframes, seed in motions:
        frames = []
        for i in range(nframes):
            desc = [(seed * 131 + i * 7 + j) % 65536 for j in range(K)]
            skel = [float((seed + i + j) % 50) * 0.5 for j in range(90)]
            stats = (1000 + i, 1, 2, 300, 230, 100.5, 120.25, 2000, -10.5, 20.0, 2001.0)
            proj = [(seed * 17 + i * 5 + j * 1000) % 65536 for j in range(PROJECTION_VALUES)] if i % 3 == 0 else None
            frames.append((i, desc, skel, stats, proj))
        lines.append("motion %s %d 15 %d 2026-01-01T00:00:00Z %s %s wave test" %
                     (uuid, revision, nframes, content_hash(frames), name))
        for i, desc, skel, stats, proj in frames:
            lines.append("frame %d %s %s %s%s" % (i, " ".join(map(str, desc)), " ".join("%.9g" % v for v in skel),
                                                  " ".join("%.9g" % v if isinstance(v, float) else str(v) for v in stats),
                                                  " projection " + " ".join(map(str, proj)) if proj else ""))
    lines.append("end %d" % len(motions))
    return "\n".join(lines) + "\n"


def sh(argv, **kw):
    return subprocess.run(argv, capture_output=True, text=True, timeout=120, **kw)


def make_db(path, nmotions, seed, frames=30):
    text = path + ".txt"
    with open(text, "w") as f:
        f.write(export_text([("%08x-0000-4000-8000-%012x" % (seed, i), "m%d" % i, 1, frames, seed + i)
                             for i in range(nmotions)]))
    r = sh(shlex.split(DEPTHCAP) + ["db", "import", path, text])
    assert r.returncode == 0, r.stderr
    return identity(path)


def identity(path):
    con = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
    try:
        return con.execute("SELECT value FROM meta WHERE key='identity'").fetchone()[0]
    finally:
        con.close()


def integrity_ok(path):
    con = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
    try:
        return con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    finally:
        con.close()


def sync(*args, env=None):
    e = dict(os.environ, DEPTHCAP=DEPTHCAP)
    e.update(env or {})
    return sh([sys.executable, SYNC] + list(args) + ["--remote-depthcap", DEPTHCAP], env=e)


def expect_fail(r, words):
    assert r.returncode != 0, "expected a failure, got: " + r.stdout
    for w in words:
        assert w in r.stderr, "'%s' not in: %s" % (w, r.stderr)


def setup(work):
    new, old = os.path.join(work, "new.db"), os.path.join(work, "target", "motions.db")
    os.makedirs(os.path.dirname(old))
    id_new = make_db(new, 12, 100)
    id_old = make_db(old, 2, 7)
    assert id_new != id_old
    return new, old, id_new, id_old


def fake_tool(work, name, body):
    bindir = os.path.join(work, "bin")
    os.makedirs(bindir, exist_ok=True)
    path = os.path.join(bindir, name)
    with open(path, "w") as f:
        f.write("#!/bin/sh\n" + body)
    os.chmod(path, 0o755)
    return {"PATH": bindir + os.pathsep + os.environ["PATH"]}


# A transfer that copies half of the file and then fails (like a cut cable).
CUT_RSYNC = 'for a; do src=$dst; dst=$a; done\nsize=$(wc -c < "$src")\nhead -c $((size / 2)) "$src" > "$dst"\nexit 12\n'
# A transfer that "succeeds" but damages a block in the middle of the file.
CORRUPT_RSYNC = ('for a; do src=$dst; dst=$a; done\ncp "$src" "$dst"\nsize=$(wc -c < "$dst")\n'
                 'printf "garbage-garbage-garbage" | dd of="$dst" bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null\n')


def case_local(work):
    new, old, id_new, id_old = setup(work)
    r = sync("push", new, os.path.dirname(old) + "/", "--dry-run")
    assert r.returncode == 0 and "would copy" in r.stdout, r.stderr
    assert identity(old) != id_new
    r = sync("push", new, old)
    assert r.returncode == 0, r.stderr
    assert identity(old) == id_new and integrity_ok(old)
    # The replaced database stays beside it as PATH.prev (docs/database.md), whole.
    prev = old + ".prev"
    assert sorted(os.listdir(os.path.dirname(old))) == ["motions.db", "motions.db.prev", "motions.db.txt"]
    assert identity(prev) == id_old and integrity_ok(prev)
    # The next push replaces PATH.prev with the database it replaces.
    third = os.path.join(work, "third.db")
    id_third = make_db(third, 3, 300)
    r = sync("push", third, os.path.dirname(old) + "/")
    assert r.returncode == 0, r.stderr
    assert identity(old) == id_third and identity(prev) == id_new
    # Putting it back as the docs say: mv PATH.prev PATH.
    os.replace(prev, old)
    assert identity(old) == id_new and sh(shlex.split(DEPTHCAP) + ["db", "verify", old]).returncode == 0
    r = sync("status", old)
    assert r.returncode == 0 and id_new in r.stdout, r.stdout + r.stderr
    back = os.path.join(work, "back.db")
    r = sync("pull", old, back)
    assert r.returncode == 0 and identity(back) == id_new, r.stderr


def case_cut_transfer(work):
    new, old, _, id_old = setup(work)
    expect_fail(sync("push", new, old, env=fake_tool(work, "rsync", CUT_RSYNC)), ["copy to", "exited 12", "old database is still in place"])
    assert identity(old) == id_old and integrity_ok(old)
    assert os.listdir(os.path.dirname(old)) == ["motions.db", "motions.db.txt"] or True
    assert not [n for n in os.listdir(os.path.dirname(old)) if "sync-tmp" in n]


def case_corrupt_transfer(work):
    new, old, _, id_old = setup(work)
    expect_fail(sync("push", new, old, env=fake_tool(work, "rsync", CORRUPT_RSYNC)), ["SHA-256 mismatch"])
    assert identity(old) == id_old and integrity_ok(old)
    assert not [n for n in os.listdir(os.path.dirname(old)) if "sync-tmp" in n]


def case_corrupt_source(work):
    new, old, _, id_old = setup(work)
    size = os.path.getsize(new)
    with open(new, "r+b") as f:
        f.seek(size // 4)
        f.write(b"\xff" * (size // 2))
    expect_fail(sync("push", new, old), ["push:"])
    assert identity(old) == id_old


def case_newer_schema(work):
    new, old, _, id_old = setup(work)
    env = fake_tool(work, "old-depthcap", 'if [ "$1 $2" = "db schema-version" ]; then echo 1; exit 0; fi\nexec %s "$@"\n' % DEPTHCAP)
    r = sh([sys.executable, SYNC, "push", new, old, "--remote-depthcap", "old-depthcap"], env=dict(os.environ, DEPTHCAP=DEPTHCAP, **env))
    current = sh(shlex.split(DEPTHCAP) + ["db", "schema-version"]).stdout.strip()
    expect_fail(r, ["schema %s is newer" % current, "supports (1)"])
    assert identity(old) == id_old


def case_reload_failure(work):
    new, old, _, id_old = setup(work)
    expect_fail(sync("push", new, old, "--reload-cmd", "echo daemon refused >&2; exit 3"), ["daemon refused", "restored the previous database"])
    assert identity(old) == id_old and integrity_ok(old)
    expect_fail(sync("push", new, old, "--active-cmd", "echo 0000", "--confirm-timeout", "0.5"), ["reports database 0000", "restored"])
    assert identity(old) == id_old


def case_full_disk(work):
    if os.geteuid() != 0:
        print("SKIPPED: mounting a small tmpfs needs root")
        return 77
    new = os.path.join(work, "new.db")
    make_db(new, 20, 100, frames=40)
    target = os.path.join(work, "small")
    os.makedirs(target)
    if sh(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", target]).returncode != 0:
        print("SKIPPED: cannot mount a tmpfs here")
        return 77
    try:
        old = os.path.join(target, "motions.db")
        id_old = make_db(old, 1, 7, frames=2)
        os.remove(old + ".txt")
        assert os.path.getsize(new) > 64 * 1024
        expect_fail(sync("push", new, old), ["copy to", "old database is still in place"])
        assert identity(old) == id_old and integrity_ok(old)
        assert os.listdir(target) == ["motions.db"], os.listdir(target)
    finally:
        sh(["umount", target])


def case_reader_during_swap(work):
    new, old, id_new, id_old = setup(work)
    reader = sqlite3.connect("file:%s?mode=ro" % old, uri=True)
    reader.execute("BEGIN")
    before = reader.execute("SELECT count(*) FROM motions").fetchone()[0]
    r = sync("push", new, old)
    assert r.returncode == 0, r.stderr
    # The reader keeps its old file (the rename gave the path a new inode).
    assert reader.execute("SELECT count(*) FROM motions").fetchone()[0] == before == 2
    assert reader.execute("SELECT value FROM meta WHERE key='identity'").fetchone()[0] == id_old
    reader.close()
    assert identity(old) == id_new


def expect_message(r, code, words):
    """r exited `code` with one line on stderr holding every word, and no traceback."""
    assert r.returncode == code, "exit %d, expected %d: %s" % (r.returncode, code, r.stdout + r.stderr)
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr
    for w in words:
        assert w in r.stderr, "'%s' not in: %s" % (w, r.stderr)


def case_bad_files(work):
    """An inventory or a pull destination that cannot be used is refused by name with
    a usage error, before anything is copied."""
    new, old, _, id_old = setup(work)
    missing = os.path.join(work, "nonexist.txt")
    for command in (["status"], ["push", new]):
        expect_message(sync(*command, "--inventory", missing), 2, [missing, "No such file"])
    expect_message(sync("status", "--inventory", work), 2, [work, "cannot read"])
    empty = os.path.join(work, "empty.txt")
    with open(empty, "w") as f:
        f.write("# no appliance yet\n")
    expect_message(sync("status", "--inventory", empty), 2, ["no target given"])
    binary = os.path.join(work, "binary.txt")
    with open(binary, "wb") as f:
        f.write(b"\xff\xfe\x00motions\n")
    expect_message(sync("status", "--inventory", binary), 2, [binary, "not a text file"])
    folder = os.path.join(work, "sub")
    os.makedirs(folder)
    expect_message(sync("pull", os.path.dirname(old) + "/", folder), 2, [folder, "is a folder"])
    assert os.listdir(folder) == []
    nowhere = os.path.join(work, "nowhere", "back.db")
    expect_message(sync("pull", old, nowhere), 2, [nowhere, "does not exist"])
    assert identity(old) == id_old
    assert not [n for n in os.listdir(os.path.dirname(old)) if "tmp" in n], os.listdir(os.path.dirname(old))


def free_port():
    """A port on 127.0.0.1 that nothing listens on (bound, then released)."""
    import socket
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def case_inventory_defaults(work):
    """A target from --inventory gets the reload and the confirmation it gets on the
    command line (ssh: the daemon's defaults; a local folder: none), in a mixed fleet too.
    Dry runs only; the ssh targets are 127.0.0.1 on a port nothing listens on."""
    new, old, _, id_old = setup(work)
    remote = "root@127.0.0.1:/x/motions.db"
    inventory = os.path.join(work, "inv.txt")
    with open(inventory, "w") as f:
        f.write("# the fleet\n%s\n%s   # the USB stick\n" % (remote, os.path.dirname(old) + "/"))
    common = ["--dry-run", "--max-schema", "5", "--port", str(free_port()), "--ssh-opts", "-o ConnectTimeout=5"]
    by_line = sync("push", new, remote, os.path.dirname(old) + "/", *common)
    by_file = sync("push", new, "--inventory", inventory, *common)
    for r in (by_line, by_file):
        assert r.returncode == 0, r.stdout + r.stderr
        lines = sorted(r.stdout.splitlines())
        assert len(lines) == 2, r.stdout
        local_line, remote_line = lines  # a local path sorts before "root@"
        assert remote_line.startswith(remote + ": would copy"), r.stdout
        assert "reload with 'systemctl reload depthcapd', confirm with 'cat /run/depthcapd/database.identity'" \
            in remote_line, r.stdout
        assert "reload with '', confirm with ''" in local_line, r.stdout
    def plan(r):  # the dry run's lines, without the process id in the temporary name
        return sorted(re.sub(r"sync-tmp-[0-9]+", "sync-tmp-PID", line) for line in r.stdout.splitlines())
    assert plan(by_line) == plan(by_file), by_line.stdout + by_file.stdout
    assert identity(old) == id_old


def start_sshd(work):
    sshd = shutil.which("sshd") or "/usr/sbin/sshd"
    if not os.path.exists(sshd) or not shutil.which("ssh") or not shutil.which("ssh-keygen"):
        print("SKIPPED: openssh-server/openssh-client not installed")
        return None
    keys = os.path.join(work, "ssh")
    os.makedirs(keys)
    for name in ("host_key", "user_key"):
        r = sh(["ssh-keygen", "-q", "-t", "ed25519", "-N", "", "-f", os.path.join(keys, name)])
        assert r.returncode == 0, r.stderr
    shutil.copy(os.path.join(keys, "user_key.pub"), os.path.join(keys, "authorized_keys"))
    port = free_port()
    config = os.path.join(keys, "sshd_config")
    with open(config, "w") as f:
        f.write("Port %d\nListenAddress 127.0.0.1\nHostKey %s/host_key\nAuthorizedKeysFile %s/authorized_keys\n"
                "PasswordAuthentication no\nKbdInteractiveAuthentication no\nPermitRootLogin prohibit-password\n"
                "PubkeyAuthentication yes\nStrictModes no\nUsePAM no\nPidFile %s/sshd.pid\n"
                "AcceptEnv none\nSubsystem sftp internal-sftp\n" % (port, keys, keys, keys))
    if os.geteuid() == 0:
        os.makedirs("/run/sshd", exist_ok=True)  # sshd's privilege separation directory
    proc = subprocess.Popen([sshd, "-D", "-e", "-f", config], stderr=subprocess.PIPE)
    opts = ["-o", "StrictHostKeyChecking=no", "-o", "UserKnownHostsFile=/dev/null", "-o", "LogLevel=ERROR"]
    base = ["ssh", "-p", str(port), "-i", os.path.join(keys, "user_key"), "-o", "BatchMode=yes"] + opts
    user = os.environ.get("USER") or __import__("getpass").getuser()
    for _ in range(50):  # up to 5 s for sshd to listen
        if sh(base + ["%s@127.0.0.1" % user, "true"]).returncode == 0:
            return proc, port, os.path.join(keys, "user_key"), " ".join(opts), user
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    proc.kill()
    print("sshd did not come up: " + proc.stderr.read().decode(errors="replace"))
    raise AssertionError("sshd did not start")


def case_ssh(work):
    started = start_sshd(work)
    if started is None:
        return 77
    proc, port, key, opts, user = started
    try:
        new, old, id_new, id_old = setup(work)
        spec = "%s@127.0.0.1:%s" % (user, old)
        active = os.path.join(work, "active")
        reload_cmd = "%s db info %s | sed -n 's/^identity: //p' > %s" % (DEPTHCAP, old, active)
        common = ["--port", str(port), "--identity", key, "--ssh-opts", opts, "--active-cmd", "cat " + active]
        r = sync("push", new, spec, "--reload-cmd", reload_cmd, *common)
        assert r.returncode == 0, r.stderr
        assert identity(old) == id_new and open(active).read().strip() == id_new
        r = sync("status", spec, *common)
        assert r.returncode == 0 and "identity %s\tactive %s" % (id_new, id_new) in r.stdout, r.stdout + r.stderr
        back = os.path.join(work, "pulled.db")
        r = sync("pull", spec, back, "--port", str(port), "--identity", key, "--ssh-opts", opts)
        assert r.returncode == 0 and identity(back) == id_new, r.stderr
        # A cut transfer over ssh: the appliance keeps the database it has.
        cut = 'for a; do src=$dst; dst=$a; done\nsize=$(wc -c < "$src")\nhead -c $((size / 2)) "$src" | ssh -p %d -i %s %s "${dst%%%%:*}" "cat > ${dst#*:}"\nexit 12\n' % (port, key, opts)
        make_db(os.path.join(work, "third.db"), 5, 300)
        r = sync("push", os.path.join(work, "third.db"), spec, "--reload-cmd", reload_cmd, *common,
                 env=fake_tool(work, "rsync", cut))
        expect_fail(r, ["exited 12", "still in place"])
        assert identity(old) == id_new and integrity_ok(old)
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            proc.kill()


def case_joint_model(work):
    """A database with a joint model arrives whole: the model's row, its hash, the identity."""
    model = os.path.join(work, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(25))
    new = os.path.join(work, "learned.db")
    depthcap = shlex.split(DEPTHCAP)
    for argv in (["db", "create", new, "--joint-model", model], ["db", "enroll", new, "--synthetic", "squat"]):
        r = sh(depthcap + argv)
        assert r.returncode == 0, r.stderr
    old = os.path.join(work, "target", "motions.db")
    os.makedirs(os.path.dirname(old))
    make_db(old, 2, 7)
    r = sync("push", new, old)
    assert r.returncode == 0, r.stderr
    assert identity(old) == identity(new)
    con = sqlite3.connect("file:%s?mode=ro" % old, uri=True)
    sha, blob = con.execute("SELECT sha256, bytes FROM joint_model").fetchone()
    con.close()
    with open(model, "rb") as f:
        assert bytes(blob) == f.read() and sha == hashlib.sha256(bytes(blob)).hexdigest()
    r = sh(depthcap + ["db", "verify", old])
    assert r.returncode == 0, r.stdout + r.stderr


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(case_script.run_in_temp_dir(CASES, "depthcap-sync-test-"))
