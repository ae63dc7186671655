"""What the Python end-to-end test scripts of several test folders share: one case run
by name, with the exit status ctest reads (0 passed, 1 failed, 2 bad usage, 77
skipped), and SQL applied to a database file behind the program's back.

A script finds this folder through sys.path (tests/support, from its own folder).
"""
import os
import shutil
import sqlite3
import sys
import tempfile

SKIPPED = 77  # the SKIP_RETURN_CODE of the scripts' ctest entries


class Skip(Exception):
    """A case that cannot run here (a tool or package missing): the reason is printed."""


def chosen_case(cases):
    """The case the one command-line argument names, or None after printing the usage."""
    if len(sys.argv) != 2 or sys.argv[1] not in cases:
        print("usage: %s %s" % (os.path.basename(sys.argv[0]), "|".join(sorted(cases))))
        return None
    return sys.argv[1]


def run_case(case, make=None, cleanup=lambda made: made.cleanup()):
    """Runs case(make()) (case() without make), then cleanup(what make gave) if make
    gave something. Prints the outcome and returns the exit status: 0 passed; 1 failed
    (an AssertionError, from make or the case, its message printed); 77 skipped (Skip,
    its reason printed, or the case returned 77 after printing why)."""
    made = None
    try:
        made = make() if make else None
        result = case(made) if make else case()
    except Skip as e:
        print("SKIPPED: %s" % e)
        return SKIPPED
    except AssertionError as e:
        print("FAILED: %s" % e)
        return 1
    finally:
        if made is not None:
            cleanup(made)
    if result == SKIPPED:
        return SKIPPED
    print("passed")
    return 0


def run_in_temp_dir(cases, prefix, skip_all=None):
    """main() of a script whose cases each take a new temporary folder (its path),
    removed afterwards: runs the case sys.argv[1] names and returns run_case's exit
    status, or 2 after printing the usage. skip_all: a reason no case can run here
    (printed; exit 77)."""
    name = chosen_case(cases)
    if name is None:
        return 2
    if skip_all:
        print("SKIPPED: " + skip_all)
        return SKIPPED
    return run_case(cases[name], lambda: tempfile.mkdtemp(prefix=prefix),
                    lambda folder: shutil.rmtree(folder, ignore_errors=True))


def apply_sql(path, statement):
    """Runs one SQL statement on the database file `path` and commits it."""
    con = sqlite3.connect(path)
    try:
        con.execute(statement)
        con.commit()
    finally:
        con.close()
