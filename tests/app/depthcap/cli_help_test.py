#!/usr/bin/env python3
"""Every depthcap command and subcommand, and depthcapd, answer --help and -h: exit
status 0, a "usage: depthcap NAME" line on stdout, nothing on stderr, and no work done
(the command list comes from `depthcap help --commands`, i.e. the registry itself);
and the man pages in docs/man describe every depthcap command and every depthcapd
option (the packages' autopkgtest checks the same on the installed pages). Both
executables' --version, the man pages, debian/changelog and the install commands of
README.md and docs/service.md name one release.

  cli_help_test.py      (exit 0 pass, 1 fail)

Needs DEPTHCAP and DEPTHCAPD (the executables, possibly behind an emulator) in the
environment.
"""
import os
import re
import shlex
import subprocess
import sys

DEPTHCAP = shlex.split(os.environ["DEPTHCAP"])
DEPTHCAPD = shlex.split(os.environ["DEPTHCAPD"])


def run(argv):
    r = subprocess.run(argv, capture_output=True, text=True, timeout=120, stdin=subprocess.DEVNULL)
    return r.returncode, r.stdout, r.stderr


def check_help(argv, usage):
    """A problem description, or None when `argv` printed `usage` and exited 0."""
    rc, out, err = run(argv)
    shown = usage[len("usage: "):] + " " + argv[-1]
    if rc != 0:
        return "%s: exit status %d, stderr: %s" % (shown, rc, err.strip())
    if not any(line.strip().startswith(usage) for line in out.splitlines()):
        return "%s: no line starting '%s' on stdout:\n%s" % (shown, usage, out)
    if err.strip():
        return "%s: wrote on stderr: %s" % (shown, err.strip())
    return None


SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")
MAN = os.path.join(SOURCE, "docs", "man")


def man_text(page):
    """The man page's source with roff's escaped hyphens as plain ones."""
    with open(os.path.join(MAN, page)) as f:
        return f.read().replace("\\-", "-")


def man_problems(names):
    """What docs/man/depthcap.1 and depthcapd.8 leave out of the commands and options."""
    problems = []
    page = man_text("depthcap.1")
    for name in names:
        if " " not in name and ".B " + name + "\n" not in page and ".BI \"" + name + " " not in page:
            problems.append("docs/man/depthcap.1 describes no command '%s' (.B %s)" % (name, name))
    rc, out, _ = run(DEPTHCAPD + ["--help"])
    page = man_text("depthcapd.8")
    for word in sorted(set(w.strip(".,;:()[]") for w in out.split() if w.startswith("--"))):
        option = word.split("=")[0]
        if option not in page:
            problems.append("docs/man/depthcapd.8 does not describe %s" % option)
    return problems


def version_problems():
    """Where `depthcap --version`, `depthcapd --version`, the man pages' headers, the
    install commands of the docs and the newest debian/changelog entry disagree on the
    release."""
    with open(os.path.join(SOURCE, "debian", "changelog")) as f:
        m = re.match(r"depthcap \(([^)]+)\) ", f.readline())
    if not m:
        return ["debian/changelog: no 'depthcap (VERSION)' first line"]
    release = m.group(1)
    problems = []
    for argv, name in ((DEPTHCAP, "depthcap"), (DEPTHCAPD, "depthcapd")):
        rc, out, err = run(argv + ["--version"])
        if rc != 0 or out.strip() != "%s %s" % (name, release):
            problems.append("%s --version: exit %d, '%s' (debian/changelog: %s)" % (name, rc, out.strip() + err.strip(),
                                                                                   release))
    for page in sorted(os.listdir(MAN)):
        header = next((line for line in man_text(page).splitlines() if line.startswith(".TH ")), "")
        if '"depthcap %s"' % release not in header:
            problems.append("docs/man/%s: header '%s' does not name depthcap %s" % (page, header, release))
    # The install commands a technician copies name the packages' files of this release.
    for doc in ("README.md", os.path.join("docs", "service.md")):
        with open(os.path.join(SOURCE, doc)) as f:
            installs = [line for line in f if line.startswith("sudo apt install ./depthcap")]
        if not installs:
            problems.append("%s: no 'sudo apt install ./depthcap...' line" % doc)
        for line in installs:
            for name in re.findall(r"\./(depthcap[a-z-]*_[^_ ]+)_", line):
                if not name.endswith("_" + release):
                    problems.append("%s: '%s' is not release %s: %s" % (doc, name, release, line.strip()))
    return problems


def main():
    rc, out, err = run(DEPTHCAP + ["help", "--commands"])
    names = [line.strip() for line in out.splitlines() if line.strip()]
    if rc != 0 or not names:
        print("FAIL: depthcap help --commands: rc %d, %s" % (rc, err.strip()))
        return 1
    problems = []
    # The commands the README lists must be among them (the list is not empty by accident).
    for expected in ("inspect", "eval", "db", "db enroll", "db create", "record"):
        if expected not in names:
            problems.append("depthcap help --commands does not list '%s'" % expected)
    for name in names:
        for flag in ("--help", "-h"):
            problem = check_help(DEPTHCAP + name.split() + [flag], "usage: depthcap " + name)
            if problem:
                problems.append(problem)
    for flag in ("--help", "-h"):
        problem = check_help(DEPTHCAPD + [flag], "usage: depthcapd")
        if problem:
            problems.append(problem)
    problems += man_problems(names)
    problems += version_problems()
    for p in problems:
        print("FAIL: " + p)
    if problems:
        return 1
    print("ok: --help and -h on %d commands and subcommands, and depthcapd; the man pages describe them;"
          " one release everywhere" % len(names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
