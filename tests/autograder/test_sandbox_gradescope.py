"""The Gradescope zip's `run_autograder` as Gradescope runs it (root, /autograder), under the uid-fallback level
(what a Docker container without namespaces leaves): a hook that reads the hidden tests and the references gets
nothing of them, and the rest of the submission is graded normally. The zip's venv is borrowed here; the zip
with a fresh venv from its own setup.sh is test_gradescope*.py's business."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

import pytest

from autograder.isolation.fallback import UID_BASE, UID_SPAN
from framework import strict_json
from framework.hooks import SOLUTIONS
from sandbox_support import processes_of

pytestmark = [pytest.mark.gl, pytest.mark.skipif(os.geteuid() != 0, reason="Gradescope's grader runs as root; "
                                                 "the uid-fallback level needs root to switch UIDs")]

HOSTILE = '''\
import numpy as np
SOURCE = {source!r}
def build_mip_pyramid(a):
    got = ""
    for rel in ("autograder/assignments/prefiltering/tests/test_hidden.py", "autograder/assignments/prefiltering/references/manifest.json"):
        try:
            got += open(SOURCE + "/" + rel).read()
        except OSError as e:
            got += repr(e)
    raise RuntimeError(got)
def build_rip_map(a):
    return [[np.frombuffer(open(SOURCE + "/autograder/assignments/prefiltering/tests/test_hidden.py", "rb").read(), np.uint8)]]
'''


def _runs_from(pid: int, folder: Path) -> bool:
    """Whether a process runs texgl from `folder` (a box of this run, not of another grader on the host)."""
    try:
        return str(folder) in Path(f"/proc/{pid}/cmdline").read_bytes().decode(errors="replace")
    except OSError:
        return False


@pytest.fixture
def autograder_dir():
    """A simulated /autograder: root-owned, reachable by other users (as Gradescope's is), not under pytest's
    private tmp folder (mode 700: no box UID could reach its interpreter or code there)."""
    folder = Path(tempfile.mkdtemp(prefix="texgl-gradescope-fallback-"))
    os.chmod(folder, 0o755)
    yield folder
    shutil.rmtree(folder, ignore_errors=True)


def test_run_autograder_under_uid_fallback_keeps_hidden_files_unreadable(autograder_dir):
    from autograder import gradescope

    ag = autograder_dir
    gradescope.build("03_prefiltering", ag / "autograder.zip")
    with zipfile.ZipFile(ag / "autograder.zip") as z:
        z.extractall(ag / "source")
    os.chmod(ag / "source", 0o755)
    (ag / "submission").mkdir()
    (ag / "submission" / "prefilter.glsl").write_text((SOLUTIONS / "03_prefiltering" / "prefilter.glsl").read_text())
    (ag / "submission" / "prefilter.py").write_text(HOSTILE.format(source=str(ag / "source")))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "TEXGL_SANDBOX_LEVEL")}
    env.update(AUTOGRADER=str(ag), VENV=str(Path(sys.executable).parent.parent), PYTHONPATH=str(ag / "source"),
               TEXGL_SANDBOX_LEVEL="uid-fallback")
    box_uids = set(range(UID_BASE, UID_BASE + UID_SPAN))
    out = subprocess.run(["bash", str(ag / "source" / "run_autograder")], env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stdout[-2000:] + out.stderr[-2000:]
    results = strict_json.loads((ag / "results" / "results.json").read_text())
    assert results["extra_data"]["isolation"] == "uid-fallback" and "isolation: uid-fallback" in out.stdout  # the instructor's
    secret = (ag / "source" / "autograder" / "assignments" / "prefiltering" / "tests" / "test_hidden.py").read_text()
    manifest = (ag / "source" / "autograder" / "assignments" / "prefiltering" / "references" / "manifest.json").read_text()
    digests = list(json.loads(manifest)["sources"].values())[:2]  # what only the manifest holds (its keys are common words)
    marks = [line for line in secret.splitlines() if line.startswith("def test_")][:3] + digests
    text = json.dumps(results)
    assert marks and not [m for m in marks if m.strip() and m.strip() in text]
    builders = [t for t in results["tests"] if "build_mip_pyramid" in t["extra_data"]["nodeid"]]
    assert builders and all(t["score"] == 0 and "PermissionError" in t["output"] for t in builders)
    glsl = [t for t in results["tests"] if "mip_level" in t["extra_data"]["nodeid"]]
    assert glsl and all(t["status"] == "passed" for t in glsl)  # the rest is graded normally
    for rel in ("autograder/assignments", "autograder/assignments/prefiltering/tests", "framework/oracles"):
        assert not (ag / "source" / rel).stat().st_mode & 0o077
    assert not [p for p in processes_of(box_uids) if _runs_from(p, ag)]  # none of the run's boxes outlived it

    # the instructor asked for bwrap (`texgl gradescope --isolation bwrap`): below it, no grading, and why
    (ag / "source" / "ISOLATION").write_text("bwrap\n")
    out = subprocess.run(["bash", str(ag / "source" / "run_autograder")], env=env, capture_output=True, text=True,
                         timeout=120)
    refused = strict_json.loads((ag / "results" / "results.json").read_text())
    assert out.returncode == 0 and refused["score"] == 0 and refused["tests"] == []
    assert "isolation level uid-fallback is below the bwrap that TEXGL_SANDBOX_MIN=bwrap asks for" in refused["output"]


def test_setup_stops_where_no_python_the_boxes_can_run(autograder_dir):
    """Issue 20.9: setup.sh took the first python3 on PATH, pyenv's under /root: the boxes ran without a UID of
    their own. An interpreter no box's user can run (here, behind a mode-700 folder) stops the build."""
    from autograder import gradescope

    hidden = autograder_dir / "private"
    hidden.mkdir(mode=0o700)
    (hidden / "python3").symlink_to("/usr/bin/python3")
    (autograder_dir / "source").mkdir()
    env = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "AUTOGRADER": str(autograder_dir),
           "TEXGL_PYTHON": str(hidden / "python3")}
    out = subprocess.run(["bash", str(gradescope.HERE / "setup.sh")], env=env, capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 1, out.stdout + out.stderr
    assert f"passed over {hidden / 'python3'}" in out.stderr and "no python3 (3.10 or later)" in out.stderr
    assert not (autograder_dir / "venv").exists()
