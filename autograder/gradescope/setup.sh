#!/usr/bin/env bash
# Gradescope: runs once when the autograder image is built (Ubuntu 22.04 with Python 3.10, or 24.04 with 3.12;
# as root, with network). The zip's contents are in $AUTOGRADER/source (AUTOGRADER defaults to /autograder; set
# it to rehearse elsewhere). Installs Mesa (EGL, llvmpipe, OSMesa) and Debian's venv support where they are
# missing, a virtual environment of `python3` (the first on PATH, 3.10 or later) where the unprivileged worker
# user can read it, and texgl itself with what grading needs (editable: the tests, scenes and references stay
# in source/). Then it renders once (`texgl info`), so that a machine that cannot grade fails here, at build time.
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
if ! python3 -c 'import sys; sys.exit(sys.version_info < (3, 10))'; then
    echo "setup.sh: texgl needs Python 3.10 or later; python3 is $(python3 -V 2>&1)" >&2
    exit 1
fi
python3 -m venv "$AG/venv"
"$AG/venv/bin/pip" install -q --upgrade pip
"$AG/venv/bin/pip" install -q -e "$AG/source"
chmod -R a+rX "$AG/venv" "$AG/source"
"$AG/venv/bin/texgl" info
