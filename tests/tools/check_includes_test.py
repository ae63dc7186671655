#!/usr/bin/env python3
"""tools/check-includes on small generated trees: a tree that keeps the folder rules
passes, and each kind of wrong include makes it fail naming the file and line.

  check_includes_test.py CASE     (CASE: see CASES; exit 0 pass, 1 fail)

Needs CHECK (the tool) in the environment.
"""
import os
import subprocess
import sys
import tempfile

CHECK = os.environ["CHECK"]

# A tree shaped like depthcap's: lib/core, two lib modules (b links core; c links b),
# a platform module linking b, and an executable in app/ linking everything.
GOOD = {
    "lib/CMakeLists.txt": "depthcap_library(depthcap_core SOURCES core/core.cc)\n",
    "lib/core/core.h": "#pragma once\n#include <vector>\n",
    "lib/core/core.cc": '#include "lib/core/core.h"\n#include <unistd.h>\n',
    "lib/b/CMakeLists.txt": "# b: one module\ndepthcap_library(depthcap_b\n  SOURCES b.cc\n  DEPS depthcap_core)\n",
    "lib/b/b.h": '#pragma once\n#include "lib/core/core.h"\n',
    "lib/b/only_header.h": "#pragma once\n",
    "lib/b/b.cc": '#include "lib/b/b.h"\n#include "lib/b/only_header.h"\n',
    "lib/c/CMakeLists.txt": "depthcap_library(depthcap_c SOURCES c.cc DEPS depthcap_b)\n",
    "lib/c/c.h": "#pragma once\n",
    "lib/c/c.cc": '#include "lib/c/c.h"\n#include "lib/core/core.h"\n#include "lib/b/b.h"\n',
    "platform/p/CMakeLists.txt": "depthcap_library(depthcap_p SOURCES p.cc DEPS depthcap_b dep::x)\n",
    "platform/p/p.h": "#pragma once\n",
    "platform/p/p.cc": '#include "platform/p/p.h"\n#include "lib/b/b.h"\n#include <sys/socket.h>\n',
    "app/x/CMakeLists.txt": "add_executable(x main.cc)\ntarget_link_libraries(x PRIVATE depthcap_p depthcap_c)\n",
    "app/x/main.cc": '#include "platform/p/p.h"\n#include "lib/c/c.h"\n',
}

# CASE -> (file, the line added to it, what the message must say)
BAD = {
    "lib_includes_platform": ("lib/b/b.cc", '#include "platform/p/p.h"', "lib/b/b.cc:3: lib/ includes platform/p/p.h"),
    "lib_includes_app": ("lib/c/c.h", '#include "app/x/x.h"', "lib/c/c.h:2: lib/ includes app/x/x.h"),
    "platform_includes_app": ("platform/p/p.h", '#include "app/x/x.h"', "platform/p/p.h:2: platform/ includes app/"),
    "lib_includes_device_header": ("lib/c/c.cc", "#include <OpenNI.h>",
                                   "lib/c/c.cc:4: lib/ includes the OS/device header"),
    "lib_includes_unlinked_module": ("lib/b/b.h", '#include "lib/c/c.h"',
                                     "lib/b/b.h:3: lib/b/b.h (target depthcap_b) includes lib/c/c.h of target depthcap_c"),
    "platform_includes_unlinked_module": ("platform/p/p.cc", '#include "lib/c/c.h"',
                                          "target depthcap_p) includes lib/c/c.h of target depthcap_c, which"),
    "app_includes_tests": ("app/x/main.cc", '#include "tests/support/box_person.h"', "app/ includes tests/"),
}


def write_tree(root, files):
    for path, text in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w", encoding="utf-8") as f:
            f.write(text)


def run(root):
    r = subprocess.run([sys.executable, CHECK, root], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stdout + r.stderr


def case_good_tree_passes():
    with tempfile.TemporaryDirectory() as root:
        write_tree(root, GOOD)
        rc, out = run(root)
        if rc != 0:
            return "a tree that keeps the rules failed (rc %d):\n%s" % (rc, out)
    return None


def bad_case(name):
    path, line, expected = BAD[name]
    files = dict(GOOD)
    files[path] = files[path] + line + "\n"
    with tempfile.TemporaryDirectory() as root:
        write_tree(root, files)
        rc, out = run(root)
    if rc != 1:
        return "%s: expected exit status 1, got %d:\n%s" % (name, rc, out)
    if expected not in out:
        return "%s: the message does not say '%s':\n%s" % (name, expected, out)
    if "1 include(s) against the folder rules" not in out:
        return "%s: expected exactly one problem:\n%s" % (name, out)
    return None


def case_not_a_tree():
    with tempfile.TemporaryDirectory() as root:
        rc, out = run(root)
    if rc != 2 or "no lib/ folder" not in out:
        return "a folder without lib/ gave rc %d:\n%s" % (rc, out)
    return None


CASES = {"good_tree_passes": case_good_tree_passes, "not_a_tree": case_not_a_tree}
CASES.update({name: (lambda n=name: bad_case(n)) for name in BAD})


def main():
    if len(sys.argv) != 2 or sys.argv[1] not in CASES:
        print("usage: check_includes_test.py " + "|".join(sorted(CASES)))
        return 2
    problem = CASES[sys.argv[1]]()
    if problem:
        print("FAIL: " + problem)
        return 1
    print("ok: " + sys.argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
