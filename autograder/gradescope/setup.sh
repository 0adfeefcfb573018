#!/usr/bin/env bash
# Gradescope: runs once when the autograder image is built (Ubuntu, as root). The zip's contents are in
# /autograder/source. Installs Mesa (EGL, llvmpipe, OSMesa), a virtual environment where the unprivileged
# worker user can read it, and texgl itself (editable: the tests, scenes and references stay in source/).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq python3 python3-venv python3-pip libegl1 libgl1-mesa-dri libosmesa6
python3 -m venv /autograder/venv
/autograder/venv/bin/pip install -q --upgrade pip
/autograder/venv/bin/pip install -q -e /autograder/source
chmod -R a+rX /autograder/venv /autograder/source
