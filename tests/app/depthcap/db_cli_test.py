#!/usr/bin/env python3
"""depthcap db write commands as a technician runs them, on real SQLite files.

  db_cli_test.py CASE     (CASE: see CASES below; exit 0 pass, 1 fail)

Needs DEPTHCAP (the depthcap command, possibly behind an emulator). The databases are
made here with `depthcap db enroll --synthetic` and damaged with Python's sqlite3 or by
overwriting one byte of a B-tree page.
"""
import hashlib
import os
import re
import shlex
import shutil
import sqlite3
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "support"))
import case_script  # noqa: E402
from joint_model_file import tiny_joint_model  # noqa: E402

DEPTHCAP = shlex.split(os.environ["DEPTHCAP"])
REFUSAL = "damaged database, not changed"


def db(*args):
    return subprocess.run(DEPTHCAP + ["db"] + list(args), capture_output=True, text=True, timeout=300)


def ok(*args):
    r = db(*args)
    assert r.returncode == 0, "db %s: exit %d: %s" % (" ".join(args), r.returncode, r.stderr)
    return r


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def damage_btree(path):
    """Zeroes the page-type byte of the middle page (a frames B-tree page)."""
    con = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
    page_size, pages, free = (con.execute("PRAGMA " + p).fetchone()[0] for p in ("page_size", "page_count",
                                                                                  "freelist_count"))
    con.close()
    assert free == 0 and pages > 8, (free, pages)
    with open(path, "r+b") as f:
        f.seek((pages // 2 - 1) * page_size)
        f.write(b"\0")


DAMAGES = {
    "btree": damage_btree,
    "content_hash": lambda p: case_script.apply_sql(p, "UPDATE frames SET pixel_count = 7 WHERE frame_index = 3"),
    "zero_identity": lambda p: case_script.apply_sql(p, "UPDATE meta SET value = '0000000000000000' WHERE key = 'identity'"),
    "uuid": lambda p: case_script.apply_sql(p, "UPDATE motions SET uuid = '00000000-0000-4000-8000-000000000000' WHERE id = 1"),
}


def first_motion_name(path):
    out = ok("list", path).stdout.splitlines()
    return out[1].split()[3]


def case_damaged_writes(work):
    """enroll, remove, merge, import and migrate: exit 1 naming the file, file unchanged."""
    pristine = os.path.join(work, "pristine.db")
    ok("enroll", pristine, "--synthetic", "squat,high_wave")
    src = os.path.join(work, "src.db")
    ok("enroll", src, "--synthetic", "punch")
    export = os.path.join(work, "src.txt")
    ok("export", src, export)
    name = first_motion_name(pristine)
    for kind, damage in DAMAGES.items():
        folder = os.path.join(work, kind)
        os.makedirs(folder)
        target = os.path.join(folder, "motions.db")
        shutil.copy(pristine, target)
        damage(target)
        r = db("verify", target)
        assert r.returncode == 1, "%s: verify accepted it: %s" % (kind, r.stdout)
        before = sha256(target)
        for args in (["enroll", target, "--synthetic", "punch"], ["remove", target, name], ["merge", target, src],
                     ["import", target, export], ["migrate", target]):
            r = db(*args)
            what = "%s: db %s" % (kind, args[0])
            assert r.returncode == 1, "%s: exit %d: %s%s" % (what, r.returncode, r.stdout, r.stderr)
            assert target in r.stderr and REFUSAL in r.stderr, "%s: %s" % (what, r.stderr)
            assert " added" not in r.stdout, "%s: %s" % (what, r.stdout)
            assert sha256(target) == before, what + ": the file changed"
            assert os.listdir(folder) == ["motions.db"], "%s: left %s" % (what, os.listdir(folder))
    r = ok("remove", shutil.copy(pristine, os.path.join(work, "sound.db")), name)  # a sound file still changes
    assert "removed 1 motion" in r.stdout, r.stdout


def duplicate_first_motion(text):
    """The export text with its first motion (header and frames) given twice."""
    lines = text.splitlines()
    motion_at = [i for i, line in enumerate(lines) if line.startswith("motion ")]
    end_at = len(lines) - 1
    assert lines[end_at].startswith("end "), lines[end_at]
    block = lines[motion_at[0]:motion_at[1] if len(motion_at) > 1 else end_at]
    count = int(lines[end_at].split()[1])
    return "\n".join(lines[:end_at] + block + ["end %d" % (count + 1)]) + "\n"


def case_import_duplicates(work):
    """A file holding the same motion twice: 1 added for it, 1 duplicate, 1 in the file."""
    src = os.path.join(work, "src.db")
    ok("enroll", src, "--synthetic", "squat,high_wave")
    export = os.path.join(work, "src.txt")
    ok("export", src, export)
    with open(export) as f:
        text = f.read()
    twice = os.path.join(work, "twice.txt")
    with open(twice, "w") as f:
        f.write(duplicate_first_motion(text))
    target = os.path.join(work, "new.db")
    r = ok("import", target, twice)
    assert re.search(r": 2 added, 0 replaced by a newer revision, 0 unchanged, 1 duplicate", r.stdout), r.stdout
    assert "motions: 2" in ok("info", target).stdout
    r = ok("import", target, twice)  # again: nothing new
    assert re.search(r": 0 added, 0 replaced by a newer revision, 2 unchanged, 1 duplicate", r.stdout), r.stdout


def fails(words, *args):
    r = db(*args)
    assert r.returncode == 1, "db %s: exit %d, expected 1: %s" % (" ".join(args), r.returncode, r.stdout)
    for w in words:
        assert w in r.stderr, "'%s' not in: %s" % (w, r.stderr)


def case_synthetic_list_items(work):
    """Every item of --synthetic and --heights is checked: an empty one (a stray comma)
    is named, exit 1, and an existing database is left as it was."""
    path = os.path.join(work, "lists.db")
    ok("enroll", path, "--synthetic", "squat", "--heights", "1600,1800")
    assert "motions: 2" in ok("info", path).stdout
    before = sha256(path)
    for args, words in ((["--synthetic", "squat,"], ["--synthetic: an empty motion name in 'squat,'"]),
                        (["--synthetic", "squat,,punch"], ["an empty motion name in 'squat,,punch'"]),
                        (["--synthetic", "punch", "--heights", "1700,"], ["--heights: '' is not a height in mm"]),
                        (["--synthetic", "punch", "--heights", "tall"], ["--heights: 'tall' is not a height"])):
        fails(words, "enroll", path, *args)
        assert sha256(path) == before, args
    fails(["an empty motion name"], "enroll", os.path.join(work, "new.db"), "--synthetic", ",")
    assert not os.path.exists(os.path.join(work, "new.db"))


def identity_of(path):
    return re.search(r"^identity: (\w+)$", ok("info", path).stdout, re.M).group(1)


def case_joint_model(work):
    """create --joint-model, enroll --skeleton estimated, merge/import/verify with a model."""
    model = os.path.join(work, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(40))
    with open(model, "rb") as f:
        digest = hashlib.sha256(f.read()).hexdigest()
    with_model = os.path.join(work, "model.db")
    ok("create", with_model, "--joint-model", model)
    info = ok("info", with_model).stdout
    assert "joint_model: %s (%d bytes, 1 tree, inference " % (digest[:16], os.path.getsize(model)) in info, info
    ok("enroll", with_model, "--synthetic", "squat", "--skeleton", "estimated")
    con = sqlite3.connect(with_model)
    rows = con.execute("SELECT skeleton = live_skeleton, live_skeleton IS NOT NULL FROM frames").fetchall()
    con.close()
    assert len(rows) > 10 and all(same and live for same, live in rows), rows[:3]
    ok("verify", with_model)
    # Refusals, each naming what is wrong, nothing written.
    plain = os.path.join(work, "plain.db")
    ok("enroll", plain, "--synthetic", "squat")
    fails(["needs a database with a joint model"], "enroll", plain, "--synthetic", "punch", "--skeleton", "estimated")
    before = sha256(plain)
    fails([plain, "do not compare"], "merge", plain, with_model)
    assert sha256(plain) == before
    junk = os.path.join(work, "junk.model")
    with open(junk, "wb") as f:
        f.write(b"not a model")
    fails([junk, "not a joint model"], "create", os.path.join(work, "junk.db"), "--joint-model", junk)
    assert not os.path.exists(os.path.join(work, "junk.db"))
    # Export and import carry the model: the same identity.
    text = os.path.join(work, "model.txt")
    ok("export", with_model, text)
    with open(text) as f:
        assert f.read().splitlines()[2].startswith("joint-model " + digest + " ")
    copy = os.path.join(work, "copy.db")
    ok("import", copy, text)
    assert identity_of(copy) == identity_of(with_model)
    # A damaged model: verify names it and a write refuses the file.
    case_script.apply_sql(copy, "UPDATE joint_model SET bytes = CAST(substr(bytes, 1, 40) || X'00' || substr(bytes, 42) AS BLOB)")
    r = db("verify", copy)
    assert r.returncode != 0 and "joint model" in r.stdout + r.stderr, r.stdout + r.stderr
    fails([REFUSAL], "enroll", copy, "--synthetic", "punch")


def joint_model_format(path):
    con = sqlite3.connect(path)
    (fmt,) = con.execute("SELECT format FROM joint_model").fetchone()
    con.close()
    return fmt


def case_older_inference(work):
    """A database of an older release's inference keeps working: info names it, verify
    passes, enrollment, merge, export and import keep it; mixing it with today's is refused."""
    model = os.path.join(work, "tiny.model")
    with open(model, "wb") as f:
        f.write(tiny_joint_model(40))
    today = os.path.join(work, "today.db")
    ok("create", today, "--joint-model", model)
    ok("enroll", today, "--synthetic", "squat", "--skeleton", "estimated")
    current = joint_model_format(today)
    m = re.fullmatch(r"DCFOREST \d+ inference (\d+)", current)
    assert m and int(m.group(1)) > 2, current
    older_format = current[:m.start(1)] + "2"
    older = os.path.join(work, "older.db")
    shutil.copy(today, older)
    case_script.apply_sql(older, "UPDATE joint_model SET format = '%s'" % older_format)
    info = ok("info", older).stdout
    assert "inference 2: an older release's, kept for the motions enrolled into this file; new files get %s)" \
        % m.group(1) in info, info
    ok("verify", older)
    ok("enroll", older, "--synthetic", "punch", "--skeleton", "estimated")
    assert joint_model_format(older) == older_format
    assert "motions: 2" in ok("info", older).stdout
    # Merged into a new file it keeps its inference; into today's it is refused by name.
    merged = os.path.join(work, "merged.db")
    ok("merge", merged, older)
    assert joint_model_format(merged) == older_format
    before = sha256(today)
    fails([today, "(inference %s)" % m.group(1), "(inference 2)", "do not compare"], "merge", today, older)
    assert sha256(today) == before
    # The export names the inference; its import is the same database again.
    text = os.path.join(work, "older.txt")
    ok("export", older, text)
    with open(text) as f:
        lines = f.read().splitlines()
    assert lines[0] == "depthcap-motions 2" and lines[2].split(" ")[2] == "2", lines[2][:120]
    copy = os.path.join(work, "copy.db")
    ok("import", copy, text)
    assert joint_model_format(copy) == older_format and identity_of(copy) == identity_of(older)
    # A version 1 export with a joint model does not say its inference: refused, nothing made.
    v1 = os.path.join(work, "v1.txt")
    with open(v1, "w") as f:
        parts = lines[2].split(" ")
        f.write("\n".join(["depthcap-motions 1", lines[1], " ".join(parts[:2] + parts[3:])] + lines[3:]) + "\n")
    fails([v1 + ":3", "does not say which inference"], "import", os.path.join(work, "v1.db"), v1)
    assert not os.path.exists(os.path.join(work, "v1.db"))
    # An inference this depthcap does not run: named, and the file refused.
    case_script.apply_sql(older, "UPDATE joint_model SET format = '%s'" % (current[:m.start(1)] + "1"))
    r = db("verify", older)
    said = r.stdout + r.stderr
    assert r.returncode != 0 and "'%s', this depthcap reads '%s' to '%s'" % (
        current[:m.start(1)] + "1", older_format, current) in said, said


def case_synthetic_joint_model(work):
    """train-pose --synthetic (no recording of a person needed) makes a model a new
    database takes, and that enrolls with its estimate."""
    model = os.path.join(work, "synthetic.model")
    r = subprocess.run(DEPTHCAP + ["train-pose", "--synthetic", "--phases", "1", "--trees", "1", "--depth", "6",
                                   "--features", "10", "--pixels", "60", "--out", model],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert re.search(r"train-pose: 1 trees, \d+ split nodes", r.stdout), r.stdout
    learned = os.path.join(work, "learned.db")
    ok("create", learned, "--joint-model", model)
    ok("enroll", learned, "--synthetic", "punch", "--skeleton", "estimated")
    ok("verify", learned)
    assert "joint_model: " + sha256(model)[:16] in ok("info", learned).stdout


def humanoid_bvh(path):
    """A standing performer of the 15 joints MotionFromBvh maps (cm, T pose, 2 frames)."""
    # (name, parent, offset cm, end site offset or None)
    joints = [("Hips", None, (0, 95, 0), None), ("Spine", "Hips", (0, 10, 0), None),
              ("Neck", "Spine", (0, 40, 0), None), ("Head", "Neck", (0, 10, 0), (0, 15, 0))]
    for side, x in (("Left", 1), ("Right", -1)):
        joints += [(side + "Arm", "Neck", (17 * x, -3, 0), None), (side + "ForeArm", side + "Arm", (28 * x, 0, 0), None),
                   (side + "Hand", side + "ForeArm", (25 * x, 0, 0), (8 * x, 0, 0)),
                   (side + "UpLeg", "Hips", (9 * x, -5, 0), None), (side + "Leg", side + "UpLeg", (0, -43, 0), None),
                   (side + "Foot", side + "Leg", (0, -42, 0), (0, -5, 10))]

    def block(name, depth):
        _, parent, offset, end = next(j for j in joints if j[0] == name)
        pad = "  " * depth
        head = "ROOT" if parent is None else "JOINT"
        channels = "6 Xposition Yposition Zposition" if parent is None else "3"
        lines = [pad + head + " " + name, pad + "{", pad + "  OFFSET %d %d %d" % offset,
                 pad + "  CHANNELS %s Zrotation Xrotation Yrotation" % channels]
        for child in (j[0] for j in joints if j[1] == name):
            lines += block(child, depth + 1)
        if end is not None:
            lines += [pad + "  End Site", pad + "  {", pad + "    OFFSET %d %d %d" % end, pad + "  }"]
        return lines + [pad + "}"]

    values = " ".join(["0"] * (6 + 3 * (len(joints) - 1)))
    text = "\n".join(["HIERARCHY"] + block("Hips", 0) + ["MOTION", "Frames: 2", "Frame Time: 0.1", values, values])
    with open(path, "w") as f:
        f.write(text + "\n")


def case_synthetic_joint_model_bvh(work):
    """train-pose --synthetic --bvh renders a BVH file's motion beside the built-in
    ones (every height and phase); a file it cannot use, or --bvh without
    --synthetic, is refused by name before any training."""
    bvh = os.path.join(work, "standing.bvh")
    humanoid_bvh(bvh)
    small = ["--phases", "1", "--trees", "1", "--depth", "4", "--features", "5", "--pixels", "20"]
    model = os.path.join(work, "bvh.model")
    r = subprocess.run(DEPTHCAP + ["train-pose", "--synthetic", "--bvh", bvh, "--out", model] + small,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    m = re.search(r"train-pose: the synthetic performer and 1 BVH motion, (\d+) frames \((\d+) skipped\)", r.stdout)
    assert m, r.stdout
    assert int(m.group(1)) + int(m.group(2)) == 10 * 4, r.stdout  # 9 built-in motions + 1, 4 heights, 1 phase
    missing = os.path.join(work, "missing.bvh")
    armless = os.path.join(work, "armless.bvh")
    with open(bvh) as f:
        text = f.read()
    with open(armless, "w") as f:
        f.write(text.replace("LeftForeArm", "LeftPaw"))
    for args, words in (([missing], ["missing.bvh"]), ([bvh + "," + armless], ["armless.bvh", "l_elbow"])):
        r = subprocess.run(DEPTHCAP + ["train-pose", "--synthetic", "--bvh"] + args + ["--out", model] + small,
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 1 and all(w in r.stderr for w in words), r.stderr
        assert "trees" not in r.stdout, r.stdout
    r = subprocess.run(DEPTHCAP + ["train-pose", "--data", work, "--bvh", bvh, "--out", model],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "--bvh needs --synthetic" in r.stderr, r.stderr
    for listed in (",", bvh + ","):  # an empty item, alone or after a file
        r = subprocess.run(DEPTHCAP + ["train-pose", "--synthetic", "--bvh", listed, "--out", model],
                           capture_output=True, text=True, timeout=60)
        assert r.returncode == 2 and "--bvh: expected BVH files" in r.stderr, (listed, r.stderr)


def case_learn_room(work):
    """--learn-room on an OpenNI2 source that starts with its room empty (the virtual
    camera's empty=S): those frames are learned, counted and not enrolled; for any
    other source, or out of range, it is refused by name."""
    learned = os.path.join(work, "room.db")
    # 30 frames of the room, then the punch's 60; 10 learned. A live source: a slow
    # machine (an emulator) may miss some frames, so the room's first 10 read are
    # learned whatever it misses, and the room's others are frames without a person.
    r = ok("enroll", learned, "--uri", "depthcap-virtual://synthetic?motion=punch&empty=1&loop=0", "--skeleton",
           "morph", "--learn-room", "10")
    m = re.search(r"enrolled 1 motions, (\d+) frames \(of (\d+) read; 10 of the empty room learned, skipped (\d+) "
                  r"without a person, (\d+) without an outline", r.stdout)
    assert m, r.stdout
    enrolled, read, no_person, no_outline = (int(g) for g in m.groups())
    assert read <= 90 and enrolled + no_person + no_outline == read - 10 and enrolled >= 20, r.stdout
    assert no_person <= 20, r.stdout  # the room's frames after the 10 learned, no person's
    ok("verify", learned)
    for args, message in ((["--synthetic", "punch", "--learn-room", "5"], "--learn-room is for an OpenNI2 source"),
                          (["--uri", "depthcap-virtual://synthetic", "--skeleton", "morph", "--learn-room", "901"],
                           "--learn-room takes 0..900 frames")):
        r = db("enroll", os.path.join(work, "refused.db"), *args)
        assert r.returncode == 2 and message in r.stderr, (args, r.returncode, r.stderr)
        assert not os.path.exists(os.path.join(work, "refused.db"))


def depthcap(*args):
    return subprocess.run(DEPTHCAP + list(args), capture_output=True, text=True, timeout=60)


def usage_error(args, lines):
    """`depthcap ARGS` exits 2, printing exactly `lines` on stderr (and nothing on stdout)."""
    r = depthcap(*args)
    assert r.returncode == 2, "%s: exit %d: %s" % (" ".join(args), r.returncode, r.stderr)
    assert r.stderr.splitlines() == lines, "%s:\n%s" % (" ".join(args), r.stderr)
    assert r.stdout == "", r.stdout


def case_usage_errors(work):
    """Integers out of range or overflowing, misspelt commands, subcommands and options:
    exit 2, one message naming the option or word, with the closest name; nothing made."""
    new = os.path.join(work, "new.db")
    usage_error(["db", "create", new, "--m", "4294967424"],
                ["depthcap db create: --m: 4294967424 is out of range (8..256)"])
    usage_error(["db", "create", new, "--k", "99999999999999999999"],
                ["depthcap db create: --k: 99999999999999999999 is out of range (1..128)"])
    usage_error(["db", "enroll", new, "--synthetic", "squat", "--seed", "4294967296"],
                ["depthcap db enroll: --seed: 4294967296 is out of range (0..4294967295)"])
    usage_error(["enrol"], ["depthcap: unknown command 'enrol'; did you mean 'db enroll'?",
                            "'depthcap --help' lists the commands."])
    usage_error(["db", "creat", new], ["depthcap db: unknown subcommand 'creat'; did you mean 'create'?",
                                       "'depthcap db --help' lists the subcommands."])
    usage_error(["frobnicate"], ["depthcap: unknown command 'frobnicate'", "'depthcap --help' lists the commands."])
    usage_error(["db", "create", new, "--bothsigns"],
                ["depthcap db create: unknown option '--bothsigns'; did you mean '--both-signs'? "
                 "(see 'depthcap db create --help')"])
    usage_error(["db", "create", new, "--joint-modle", "f"],
                ["depthcap db create: unknown option '--joint-modle'; did you mean '--joint-model'? "
                 "(see 'depthcap db create --help')"])
    assert not os.path.exists(new)


def case_db_help_layout(work):
    """depthcap db --help: every subcommand's name heads its entry, also one without
    arguments (schema-version), its summary on the line below."""
    r = depthcap("db", "--help")
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    at = next(i for i, line in enumerate(lines) if line.split()[:1] == ["schema-version"])
    assert lines[at + 1].strip() == "the newest schema this depthcap reads", lines[at:at + 2]
    names = [line.split()[0] for line in lines if line.startswith("  ") and not line.startswith("   ")]
    assert names[-3:] == ["import", "snapshot", "schema-version"], names


MSR = os.path.join(os.environ.get("DEPTHCAP_SHARED_DATA", ""), "msr-action3d")
MSR_DEPTH = os.path.join(MSR, "depth", "a01_s01_e01_sdepth.mat")
MSR_SKELETON = os.path.join(MSR, "skeleton", "a01_s01_e01_skeleton3D.txt")


def need_msr():
    if not os.path.exists(MSR_DEPTH) or not os.path.exists(MSR_SKELETON):
        raise case_script.Skip("no MSR Action3D sequence a01_s01_e01 under %s" % MSR)


def case_msr_frames_refused(work):
    """--frames is for an OpenNI2 source, like --learn-room: refused with --msr,
    --mat and --synthetic instead of ignored; nothing made."""
    target = os.path.join(work, "frames.db")
    for source in (["--msr", work], ["--mat", "a.mat", "--skeleton-file", "a.txt"], ["--synthetic", "squat"]):
        r = db("enroll", target, *source, "--frames", "5")
        assert r.returncode == 2 and "--frames is for an OpenNI2 source (--oni or --uri)" in r.stderr, \
            (source, r.returncode, r.stderr)
        assert not os.path.exists(target)


def case_msr_unpaired_depth(work):
    """A depth file of an --msr folder without its skeleton file is named in the
    summary on stderr, not silently left out (only those of the chosen subjects)."""
    need_msr()
    folder = os.path.join(work, "msr")
    os.makedirs(os.path.join(folder, "depth"))
    os.makedirs(os.path.join(folder, "skeleton"))
    for name in ("a01_s01_e01", "a01_s09_e01", "a02_s09_e01"):
        shutil.copy(MSR_DEPTH, os.path.join(folder, "depth", name + "_sdepth.mat"))
    shutil.copy(MSR_SKELETON, os.path.join(folder, "skeleton"))
    r = ok("enroll", os.path.join(work, "all.db"), "--msr", folder)
    assert "enrolled 1 motions" in r.stdout, r.stdout
    assert "2 depth files have no skeleton file, not enrolled: a01_s09_e01_sdepth.mat a02_s09_e01_sdepth.mat" \
        in r.stderr, r.stderr
    r = ok("enroll", os.path.join(work, "s1.db"), "--msr", folder, "--subjects", "1")
    assert "no skeleton file" not in r.stderr, r.stderr


def motion_rows(path):
    """The motions rows of an export: (name, action, source) per motion, as written
    (percent-encoded; "%" for an empty field)."""
    text = ok("export", path, os.path.join(os.path.dirname(path), "rows.txt")).stdout
    with open(os.path.join(os.path.dirname(path), "rows.txt")) as f:
        return [tuple(line.rstrip("\n").split(" ")[7:10]) for line in f if line.startswith("motion ")]


def case_mat_label(work):
    """enroll --mat labels a file named like MSR's as --msr does (action and source
    from the name); any other name by its stem, no action; --name/--action override.
    A skeleton file that is not text is named with its line, its bytes escaped."""
    need_msr()
    target = os.path.join(work, "mat.db")
    ok("enroll", target, "--mat", MSR_DEPTH, "--skeleton-file", MSR_SKELETON)
    take = shutil.copy(MSR_DEPTH, os.path.join(work, "take1.mat"))
    ok("enroll", target, "--mat", take, "--skeleton-file", MSR_SKELETON)
    ok("enroll", target, "--mat", MSR_DEPTH, "--skeleton-file", MSR_SKELETON, "--name", "wave2", "--action", "wave")
    rows = sorted(motion_rows(target))
    assert rows == [("a01_s01_e01", "high%20arm%20wave", "msr-action3d/a01_s01_e01"), ("take1", "%", "take1.mat"),
                    ("wave2", "wave", "msr-action3d/a01_s01_e01")], rows
    garbage = os.path.join(work, "garbage.db")
    with open(garbage, "wb") as f:
        f.write(b"SQLite format 3\x00\x10\x00\x01\x01\x00@  \x1b\x07\n")
    r = subprocess.run(DEPTHCAP + ["db", "enroll", target, "--mat", MSR_DEPTH, "--skeleton-file", garbage],
                       capture_output=True, timeout=60)
    assert r.returncode == 1, r.stderr
    assert (garbage + ":1: expected four numbers 'x y z confidence', found 'SQLite format 3\\x00\\x10").encode() \
        in r.stderr, r.stderr
    assert not any(b < 0x20 and b != 0x0a or b >= 0x7f for b in r.stderr), r.stderr


def case_list_names(work):
    """db list: a name with a newline or a tab is shown escaped on its one line, and
    the name column is as wide as the longest name, so the action column stays put."""
    need_msr()
    target = os.path.join(work, "names.db")
    names = ["a name much longer than fourteen letters", "two\nlines\tand a tab", "short"]
    for name in names:
        ok("enroll", target, "--mat", MSR_DEPTH, "--skeleton-file", MSR_SKELETON, "--name", name, "--action", "wave")
    lines = ok("list", target).stdout.splitlines()
    assert len(lines) == 4, lines
    assert any("two\\nlines\\tand a tab" in line for line in lines), lines
    action_at = lines[0].index("action")
    assert all(line[action_at:] == "wave" for line in lines[1:]), "\n".join(lines)


def case_verify_names_once(work):
    """db verify on a damaged file names it once per problem, and counts "1 problem",
    "2 problems"."""
    pristine = os.path.join(work, "pristine.db")
    ok("enroll", pristine, "--synthetic", "squat,high_wave")
    for kind, count in (("btree", "problems)"), ("content_hash", "(2 problems)"), ("uuid", "(1 problem)")):
        target = os.path.join(work, kind + ".db")
        shutil.copy(pristine, target)
        DAMAGES[kind](target)
        r = db("verify", target)
        assert r.returncode == 1, r.stdout
        assert "%s: %s:" % (target, target) not in r.stderr, r.stderr
        assert count in r.stderr, r.stderr


def case_export_stdout(work):
    """db export DB - writes the text on standard output (a pipe), the summary on
    stderr, the same text as into a file; no file named '-' appears."""
    src = os.path.join(work, "src.db")
    ok("enroll", src, "--synthetic", "squat")
    ok("export", src, os.path.join(work, "file.txt"))
    r = subprocess.run(DEPTHCAP + ["db", "export", src, "-"], capture_output=True, timeout=60, cwd=work)
    assert r.returncode == 0, r.stderr
    with open(os.path.join(work, "file.txt"), "rb") as f:
        assert r.stdout == f.read()
    assert b"standard output: 1 motions" in r.stderr, r.stderr
    assert sorted(os.listdir(work)) == ["file.txt", "src.db"], os.listdir(work)
    copy = os.path.join(work, "copy.db")
    ok("import", copy, os.path.join(work, "file.txt"))
    assert identity_of(copy) == identity_of(src)


CASES = {name[5:]: fn for name, fn in globals().items() if name.startswith("case_")}


if __name__ == "__main__":
    sys.exit(case_script.run_in_temp_dir(CASES, "depthcap-db-cli-"))
