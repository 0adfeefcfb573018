#!/usr/bin/env bash
# Gradescope: runs once when the autograder image is built (Ubuntu 22.04 with Python 3.10, or 24.04 with 3.12;
# as root, with network). The zip's contents are in $AUTOGRADER/source (AUTOGRADER defaults to /autograder; set
# it to rehearse elsewhere). Installs Mesa (EGL, llvmpipe, OSMesa) and Debian's venv support where they are
# missing, then a virtual environment where the boxes' users can run it, and texgl itself with what grading
# needs (editable: the tests, scenes and references stay in source/). The venv's interpreter is the first
# `python3` (3.10 or later) among TEXGL_PYTHON (if set), those on PATH, then /usr/bin/python3, that a user with
# no rights of its own can run: one under /root (pyenv's, mode 700) would leave the boxes without a UID of
# their own, where the no-fork limit does not bind root. None such: the build stops. Last, `texgl info` says the
# isolation level grading will run at, and fails the build when it is below the zip's ISOLATION (the weakest
# level the instructor accepts, `texgl gradescope --isolation`), as it does when this machine cannot render.
set -euo pipefail
AG="${AUTOGRADER:-/autograder}"
PACKAGES="python3 python3-venv libegl1 libgl1-mesa-dri libosmesa6 bubblewrap"  # bubblewrap: the boxes, where the container allows namespaces
missing=$(for p in $PACKAGES; do
    [ "$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null)" = "ii " ] || echo "$p"
done)
if [ -n "$missing" ]; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq $missing
fi
# a box's UID: no passwd entry, no group, like the sandbox's (fallback.py's UID_BASE); `env` execs the interpreter
# as that UID (setpriv resolves its own argument before it drops the UID)
reachable() { setpriv --reuid=60000 --regid=60000 --clear-groups env "$1" -c 'import sys; sys.exit(sys.version_info < (3, 10))' 2>/dev/null; }
if [ -n "${TEXGL_PYTHON:-}" ]; then candidates="$TEXGL_PYTHON"; else candidates="$(type -ap python3 || true) /usr/bin/python3"; fi
PYTHON=""
for candidate in $candidates; do
    if reachable "$candidate"; then PYTHON="$candidate"; break; fi
    echo "setup.sh: passed over $candidate: not Python 3.10 or later that a box's user (UID 60000) can run" >&2
done
if [ -z "$PYTHON" ]; then
    echo "setup.sh: no python3 (3.10 or later) that the boxes' users can run among: $candidates" >&2
    exit 1
fi
echo "setup.sh: the venv's interpreter is $PYTHON ($("$PYTHON" -V 2>&1))"
"$PYTHON" -m venv "$AG/venv"
"$AG/venv/bin/pip" install -q --upgrade pip
"$AG/venv/bin/pip" install -q -e "$AG/source"
# bytecode for the code the boxes run (read-only, with -B: without it each box compiles it from source)
"$AG/venv/bin/python" -m compileall -q "$AG/source/framework" "$AG/source/autograder" > /dev/null
chmod -R a+rX "$AG/venv" "$AG/source"
TEXGL_SANDBOX_MIN="$(cat "$AG/source/ISOLATION")" "$AG/venv/bin/texgl" info
