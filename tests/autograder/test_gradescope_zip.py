"""The Gradescope zip, end to end: built by `texgl gradescope`, unpacked into a simulated /autograder (source/,
submission/, results/; the scripts' AUTOGRADER points there), its setup.sh run into a fresh venv (pip from PyPI,
nothing borrowed from the project's venv; apt-get only for what is missing), then run_autograder on a solution
(uploaded in its folder), a stub, a hook that does not compile, a venv that lost pytest and a missing venv. Every
run leaves a results.json that Gradescope's schema accepts, with the expected score. Once with the system's python3, and once more with a
Python 3.10 first on PATH where the machine has one (Gradescope's Ubuntu 22.04 image runs 3.10; passed over
where no box's user can run it)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from autograder.assignments import discover

from framework import strict_json
from framework.hooks import ASSIGNMENTS, ROOT, SOLUTIONS

pytestmark = pytest.mark.gl
ASSIGNMENT = "01_mapping"
SYSTEM_PATH = "/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin"  # none of the project's venv


def _python310() -> Path | None:
    found = shutil.which("python3.10", path=SYSTEM_PATH)
    if found:
        return Path(found)
    pyenv = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv")) / "versions"
    return next(iter(sorted(pyenv.glob("3.10*/bin/python3.10"))), None)


def _others_can_run(path: Path) -> bool:
    """Whether a user other than the owner (the worker's `nobody`) can reach and run `path`."""
    path = path.resolve()
    return (path.stat().st_mode & 0o005) == 0o005 and all(p.stat().st_mode & 0o001 for p in path.parents)


PYTHON310 = _python310()


@dataclass
class Autograder:
    root: Path
    env: dict[str, str]

    def run(self, submission: dict[str, str], **env: str) -> dict:
        """run_autograder on the submission's files; the results.json it leaves."""
        folder = self.root / "submission"
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        for name, text in submission.items():
            (folder / name).parent.mkdir(parents=True, exist_ok=True)
            (folder / name).write_text(text)
        subprocess.run(["bash", str(self.root / "source" / "run_autograder")], env={**self.env, **env},
                       capture_output=True, text=True, timeout=300, check=True)
        return strict_json.loads((self.root / "results" / "results.json").read_text())


@pytest.fixture(scope="module", params=["python3"] + (["python3.10"] if PYTHON310 else []))
def autograder(request, tmp_path_factory):
    """The zip unpacked in a folder the worker's user can reach, and set up with `request.param` first on PATH."""
    from autograder import gradescope

    root = Path(tempfile.mkdtemp(prefix="texgl-gradescope-"))  # not under pytest's tmp (mode 700: nobody is out)
    root.chmod(0o755)
    request.addfinalizer(lambda: shutil.rmtree(root, ignore_errors=True))
    gradescope.build(ASSIGNMENT, root / "autograder.zip")
    with zipfile.ZipFile(root / "autograder.zip") as z:
        z.extractall(root / "source")
    for script in gradescope.SCRIPTS:  # zipfile drops the mode bits
        (root / "source" / script).chmod(0o755)
    (root / "results").mkdir()
    env = {"PATH": SYSTEM_PATH, "HOME": os.environ.get("HOME", "/root"), "LANG": "C.UTF-8", "AUTOGRADER": str(root),
           "PYTHONNOUSERSITE": "1"}
    if request.param == "python3.10":
        first = tmp_path_factory.mktemp("python310")
        (first / "python3").symlink_to(PYTHON310)
        env["PATH"] = f"{first}:{SYSTEM_PATH}"
        # pyenv's 3.10 lives under /root (mode 700), where no box's user can run it (issue 20.9: boxes without
        # a UID of their own, and a fork that succeeded): setup.sh passes over it (Ubuntu's /usr/bin/python3.10
        # is out of that trouble)
    setup = subprocess.run(["bash", str(root / "source" / "setup.sh")], env=env, capture_output=True, text=True,
                           timeout=600)
    assert setup.returncode == 0, setup.stdout[-3000:] + setup.stderr[-3000:]
    assert "isolation " in setup.stdout  # texgl info: the level grading will run at
    if request.param == "python3.10" and not _others_can_run(PYTHON310):
        assert f"passed over {first / 'python3'}" in setup.stderr
    return Autograder(root, env)


@pytest.fixture(scope="module")
def schema():
    return json.loads((ROOT / "autograder" / "schemas" / "gradescope_results.schema.json").read_text())


def _valid(results: dict, schema: dict) -> dict:
    import jsonschema

    jsonschema.validate(results, schema)
    return results


def test_the_zip_holds_the_scripts_and_the_grader_not_the_solutions(tmp_path):
    from autograder import gradescope

    gradescope.build(ASSIGNMENT, tmp_path / "a.zip")
    with zipfile.ZipFile(tmp_path / "a.zip") as z:
        names = set(z.namelist())
        assert {"setup.sh", "run_autograder", "fallback_results.py", "ASSIGNMENT"} <= names
        assert all((z.getinfo(s).external_attr >> 16) & 0o111 for s in gradescope.SCRIPTS)
        assert "autograder/assignments/mapping/tests/test_hidden.py" in names
        assert "autograder/assignments/mapping/references/manifest.json" in names
        assert not any(n.startswith("solutions/") for n in names)
        # of the assignment folders, everything: the oracles, the hidden tests, every scene and reference
        for folder in discover():
            kept = {p.relative_to(ROOT).as_posix() for p in folder.folder.rglob("*")
                    if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc"}
            assert kept and kept <= names, folder.name


def test_setup_makes_a_fresh_venv_of_the_first_python_on_path_the_boxes_can_run(autograder):
    venv = autograder.root / "venv"
    config = (venv / "pyvenv.cfg").read_text()
    assert "include-system-site-packages = false" in config
    python = next(p for p in [*autograder.env["PATH"].split(":"), "/usr/bin"]
                  if Path(p, "python3").exists() and _others_can_run(Path(p, "python3"))) + "/python3"
    assert _others_can_run(venv / "bin" / "python")
    version = subprocess.run([python, "-c", "import sys; print('%d.%d' % sys.version_info[:2])"],
                             capture_output=True, text=True, check=True).stdout.strip()
    where = subprocess.run([str(venv / "bin" / "python"), "-c",
                            "import sys, framework, pytest; print('%d.%d' % sys.version_info[:2]); "
                            "print(framework.__file__); print(pytest.__file__)"],
                           env={"PATH": autograder.env["PATH"]}, cwd="/", capture_output=True, text=True, check=True)
    got_version, framework_file, pytest_file = where.stdout.split()
    assert got_version == version
    assert framework_file.startswith(str(autograder.root / "source" / "framework"))  # editable, from the zip
    assert pytest_file.startswith(str(venv))  # a dependency of grading, in the fresh venv


def test_a_solution_scores_full_marks_uploaded_in_its_folder(autograder, schema):
    """An upload of 01_mapping/mapping.glsl (a zip of the folder, which Gradescope unzips) is read as `texgl
    grade` and grade-batch read it (autograder.submission); the other runs here upload the files flat."""
    results = _valid(autograder.run({f"{ASSIGNMENT}/mapping.glsl": (SOLUTIONS / ASSIGNMENT / "mapping.glsl").read_text()}),
                     schema)
    assert results["tests"] and all(t["status"] == "passed" for t in results["tests"])
    assert results["score"] == sum(t["max_score"] for t in results["tests"]) > 0
    assert f"the hook files are taken from {ASSIGNMENT}/" in results["output"]


def test_a_stub_scores_zero_not_implemented(autograder, schema):
    results = _valid(autograder.run({"mapping.glsl": (ASSIGNMENTS / ASSIGNMENT / "mapping.glsl").read_text()}), schema)
    assert results["score"] == 0 and results["tests"]
    assert all(t["status"] == "failed" and t["output"].startswith("not implemented") for t in results["tests"])


def test_a_hook_that_does_not_compile_scores_zero_naming_the_file(autograder, schema):
    text = (SOLUTIONS / ASSIGNMENT / "mapping.glsl").read_text().replace("return (p.xy + 1.0) * 0.5;", "return p.xy +;")
    results = _valid(autograder.run({"mapping.glsl": text}), schema)
    assert results["score"] == 0 and results["tests"]
    assert all(t["status"] == "failed" for t in results["tests"])
    assert any("mapping.glsl" in t["output"] for t in results["tests"])


def test_a_venv_without_pytest_leaves_a_results_json_with_the_error(autograder, schema):
    """The bug of issue 8 §7: texgl installed without pytest died at import, and Gradescope showed nothing."""
    site = next((autograder.root / "venv" / "lib").glob("python3*/site-packages"))
    hidden = [(site / name, site / f"{name}.hidden") for name in ("pytest", "_pytest")]
    for path, away in hidden:
        path.rename(away)
    try:
        results = _valid(autograder.run({"mapping.glsl": "vec2 planar_uv(vec3 p) { return p.xy; }"}), schema)
    finally:
        for path, away in hidden:
            away.rename(path)
    assert results["score"] == 0 and results["tests"] == []
    assert results["output"].startswith("Grading could not run (texgl grade exited with 1, without results)")
    assert "No module named 'pytest'" in results["output"]


def test_no_venv_at_all_still_leaves_a_results_json(autograder, schema):
    results = _valid(autograder.run({}, VENV=str(autograder.root / "no-venv")), schema)
    assert results["score"] == 0 and results["tests"] == []
    assert results["output"].startswith("Grading could not run (texgl grade exited with 127, without results)")


@pytest.mark.parametrize("code, text, kept", [
    (0, '{"score": 3, "tests": []}', True), (1, '{"score": 0, "tests": []}', True),
    (2, '{"score": 0, "tests": []}', False), (0, "{", False), (0, '{"tests": []}', False), (1, None, False),
])
def test_fallback_keeps_only_a_graded_results_json(tmp_path, schema, code, text, kept):
    from autograder.gradescope import fallback_results

    results, log = tmp_path / "results" / "results.json", tmp_path / "log"
    if text is not None:
        results.parent.mkdir()
        results.write_text(text)
    log.write_text("error: submission: no mapping.glsl\n")
    assert fallback_results.main(["fallback_results.py", str(results), str(code), str(log)]) == 0
    if kept:
        assert results.read_text() == text
        return
    data = _valid(json.loads(results.read_text()), schema)
    first = "Your submission could not be graded" if code == 2 else f"Grading could not run (texgl grade exited with {code}"
    assert data["score"] == 0 and data["tests"] == [] and data["output"].startswith(first)
    assert data["output"].endswith("error: submission: no mapping.glsl\n")
    assert data["extra_data"]["status"] == ("not a submission" if code == 2 else "grader error")
