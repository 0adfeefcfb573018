"""`texgl package-student DIR`: the student repository has what `texgl grade` needs and nothing that gives the
solutions away (solutions/, hidden tests, hidden references, recorded probe values, solution code)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from framework.hooks import ROOT, SOLUTIONS

pytestmark = pytest.mark.gl


@pytest.fixture(scope="module")
def package(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("student") / "repo"
    r = subprocess.run([sys.executable, "-m", "framework.cli", "package-student", str(dest)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return dest


def _files(folder: Path) -> list[Path]:
    return [p for p in folder.rglob("*") if p.is_file()]


def _solution_lines() -> set[str]:
    """The code lines inside every assignment's BEGIN/END SOLUTION blocks: not their TODO/STUB prompts nor any
    comment, and not trivial ones (at most 20 non-space characters: `return x;`, `}`, `float q = 0.0;`), which a
    framework file may hold by chance."""
    lines = set()
    for path in SOLUTIONS.rglob("*"):
        if path.suffix not in (".glsl", ".py"):
            continue
        inside = False
        for line in path.read_text().splitlines():
            text = line.strip()
            if re.match(r"(//|#)\s*BEGIN SOLUTION", text):
                inside = True
            elif re.match(r"(//|#)\s*END SOLUTION", text):
                inside = False
            elif inside and len("".join(text.split())) > 20 and not text.startswith(("//", "#")):
                lines.add(text)
    return lines


def test_package_leaves_out_solutions_and_hidden_material(package):
    rels = {p.relative_to(package).as_posix() for p in _files(package)}
    assert not any(r.startswith(("solutions/", "tests/", "benchmarks/")) for r in rels)
    assert not any(Path(r).name.startswith("test_hidden") for r in rels)
    assert not any(Path(r).name in ("probes.npz", "manifest.json") for r in rels)  # recorded solution values
    for assignment in ("01_mapping", "02_reconstruction", "03_prefiltering"):
        public = (ROOT / "autograder" / "tests" / assignment / "test_public.py").read_text()
        hidden = (ROOT / "autograder" / "tests" / assignment / "test_hidden.py").read_text()
        for ref in (ROOT / "autograder" / "references" / assignment).glob("*.exr"):
            shipped = f"autograder/references/{assignment}/{ref.name}" in rels
            assert shipped == (f'"{ref.stem}"' in public), ref  # public references only
            if f'"{ref.stem}"' in hidden and f'"{ref.stem}"' not in public:
                assert not shipped
        assert f"autograder/tests/{assignment}/test_public.py" in rels
        assert f"assignments/{assignment}/README.md" in rels
    # no solution file's content, and no line of solution code, anywhere in the package
    solution_texts = {p.read_bytes() for p in SOLUTIONS.rglob("*") if p.is_file() and p.suffix in (".glsl", ".py")}
    code = _solution_lines()
    assert len(code) > 50  # every assignment's blocks (105 lines when written)
    # strictly: no exceptions, the framework's own support code (prefilter_support.glsl) and the oracles
    # (independent float64 implementations, shipped because the public tests judge with them) included
    for p in _files(package):
        data = p.read_bytes()
        assert data not in solution_texts, p
        if p.suffix in (".glsl", ".py", ".md", ".toml", ".json", ".txt"):
            text = data.decode(errors="replace")
            leaked = [line for line in code if line in text]
            assert not leaked, f"{p.relative_to(package)} holds solution code: {leaked[:3]}"
    # the stubs are the current handout
    for p in (ROOT / "assignments").rglob("*"):
        if p.is_file():
            assert (package / p.relative_to(ROOT)).read_bytes() == p.read_bytes()


def test_grade_runs_inside_the_package_and_scores_the_stubs_0(package, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH",)}
    env["PYTHONPATH"] = str(package)  # the package's own framework/ and autograder/, not this repository's
    r = subprocess.run([sys.executable, "-m", "framework.cli", "grade", "01_mapping", "--hidden",
                        "--results", str(tmp_path / "results.json"), "--artifacts", str(tmp_path / "art")],
                       cwd=package, env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 1, r.stdout + r.stderr  # 1: tests failed (not implemented), not a crash (2)
    assert f"for {package.resolve()}/assignments/01_mapping" in r.stdout, r.stdout
    assert "no hidden tests" in r.stdout
    data = json.loads((tmp_path / "results.json").read_text())
    assert data["score"] == 0 and data["tests"]
    assert all(t["output"].startswith("not implemented") for t in data["tests"])


def test_package_refuses_a_non_empty_folder_without_force(tmp_path):
    from framework import student_package
    from framework.errors import TexglError

    (tmp_path / "keep.txt").write_text("mine")
    with pytest.raises(TexglError, match="not empty"):
        student_package.write(tmp_path)
    with pytest.raises(TexglError, match="outside"):
        student_package.write(ROOT / "assignments" / "x")
    written = student_package.write(tmp_path, force=True)
    assert "autograder/plugin.py" in written and (tmp_path / "keep.txt").read_text() == "mine"


def test_a_bare_install_says_texgl_is_used_from_its_repository(tmp_path):
    """What a non-editable `pip install .` leaves: the Python packages only. grade says what to do (exit 2)."""
    import shutil

    for name in ("framework", "autograder"):
        shutil.copytree(ROOT / name, tmp_path / name, ignore=shutil.ignore_patterns(
            "__pycache__", "tests", "scenes", "references", "schemas"))
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}
    r = subprocess.run([sys.executable, "-m", "framework.cli", "grade", "01_mapping"], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "pip install -e ." in r.stderr, r.stdout + r.stderr
