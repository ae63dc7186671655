#!/usr/bin/env python3
"""Every depthcap command and subcommand, and depthcapd, answer --help and -h: exit
status 0, a "usage: depthcap NAME" line on stdout, nothing on stderr, and no work done
(the command list comes from `depthcap help --commands`, i.e. the registry itself).

  cli_help_test.py      (exit 0 pass, 1 fail)

Needs DEPTHCAP and DEPTHCAPD (the executables, possibly behind an emulator) in the
environment.
"""
import os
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
    for p in problems:
        print("FAIL: " + p)
    if problems:
        return 1
    print("ok: --help and -h on %d commands and subcommands, and depthcapd" % len(names))
    return 0


if __name__ == "__main__":
    sys.exit(main())
