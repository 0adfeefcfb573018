"""`texgl package-student DIR`: the student repository has what `texgl grade` needs and nothing that gives the
solutions away (solutions/, hidden tests, hidden references, recorded probe values, solution code)."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from autograder.assignments import ORACLE_GLOB, discover, get
from framework import strict_json
from framework import student_package
from framework.hooks import ROOT, SOLUTIONS

pytestmark = pytest.mark.gl
ASSIGNMENTS = ("01_mapping", "02_reconstruction", "03_prefiltering", "05_environment")
DEFINITION = r"^\s*(?:def|void|bool|u?int|float|[biu]?vec[234]|mat[234])\s+([a-z]\w*)\s*\("  # Python or GLSL


@pytest.fixture(scope="module")
def package(tmp_path_factory) -> Path:
    dest = tmp_path_factory.mktemp("student") / "repo"
    r = subprocess.run([sys.executable, "-m", "framework.cli", "package-student", str(dest)], cwd=ROOT,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return dest


def _texgl(package: Path, *args: str, timeout: float = 120) -> subprocess.CompletedProcess:
    """texgl run from the package (its own framework/ and autograder/, not this repository's)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(package)
    return subprocess.run([sys.executable, "-m", "framework.cli", *args], cwd=package, env=env,
                          capture_output=True, text=True, timeout=timeout)


def _grade(package: Path, assignment: str, tmp_path: Path, *options: str) -> tuple[subprocess.CompletedProcess, dict]:
    results = tmp_path / f"{assignment}.json"
    r = _texgl(package, "grade", assignment, "--results", str(results), "--artifacts", str(tmp_path / "art"), *options)
    return r, strict_json.loads(results.read_text()) if results.is_file() else {}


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
    assert not any(r.startswith(("solutions/", "tests/", "benchmarks/", "docs/")) for r in rels)  # docs/: measurements
    assert not any(Path(r).name.startswith("test_hidden") for r in rels)
    assert not any(Path(r).name in ("probes.npz", "manifest.json") for r in rels)  # recorded solution values
    # no oracle: of framework/oracles/ only the acceptance model, and no function of an oracle module's name or
    # of a hook's name defined anywhere but in the stubs
    from framework.hookspec import HOOKS

    assert {r for r in rels if r.startswith("framework/oracles/")} == {"framework/oracles/__init__.py",
                                                                       "framework/oracles/expect.py"}
    oracles = [p for a in discover() for p in a.folder.glob(ORACLE_GLOB)]
    assert len(oracles) >= 9 and not {p.relative_to(ROOT).as_posix() for p in oracles} & rels
    references = {name for path in oracles
                  for name in re.findall(r"^def ([a-z]\w*)\(", path.read_text(), re.M)} | set(HOOKS)
    assert len(references) > 20
    for p in _files(package):
        if p.suffix in (".py", ".glsl") and not p.relative_to(package).parts[0] == "assignments":
            defined = set(re.findall(DEFINITION, p.read_text(), re.M)) & references
            assert not defined, f"{p.relative_to(package)} defines what a hook or an oracle computes: {defined}"
    for assignment in ASSIGNMENTS:
        folder = get(assignment)
        public = (folder.tests / "test_public.py").read_text()
        hidden = (folder.tests / "test_hidden.py").read_text()
        for ref in folder.references.glob("*.exr"):
            shipped = f"{folder.relative}/references/{ref.name}" in rels
            assert shipped == (f'"{ref.stem}"' in public), ref  # public references only
            if f'"{ref.stem}"' in hidden and f'"{ref.stem}"' not in public:
                assert not shipped
        assert f"{folder.relative}/tests/test_public.py" in rels
        assert f"{folder.relative}/tests/test_hidden.py" not in rels
        assert not [r for r in rels if r.startswith(f"{folder.relative}/oracle")]  # no oracle (oracle*.py)
        assert f"assignments/{assignment}/README.md" in rels
        assert {f"{folder.relative}/references/expectations.npz",
                f"{folder.relative}/references/expectations.json"} <= rels  # what the public tests replay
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


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_the_packages_public_tests_give_the_stubs_0(package, assignment, tmp_path):
    """Replayed from the recordings (the package has no oracle): every test not implemented, score 0."""
    r, data = _grade(package, assignment, tmp_path, *(["--hidden"] if assignment == "01_mapping" else []))
    assert r.returncode == 1, r.stdout + r.stderr  # 1: tests failed (not implemented), not a crash (2)
    assert r.stdout.splitlines()[0] == f"grading assignments/{assignment} (your hooks)", r.stdout
    assert f"for {package.resolve()}/assignments/{assignment}" in r.stdout, r.stdout
    assert data["score"] == 0 and data["tests"]
    assert all(t["output"].startswith("not implemented") for t in data["tests"]), r.stdout
    if assignment == "01_mapping":
        assert "no hidden tests" in r.stdout


@pytest.fixture(scope="module")
def solved(package, tmp_path_factory) -> Path:
    """A copy of the package whose assignments/ hold the solutions, as a student who wrote them all would."""
    import shutil

    dest = tmp_path_factory.mktemp("solved") / "repo"
    shutil.copytree(package, dest)
    for assignment in ASSIGNMENTS:
        shutil.copytree(SOLUTIONS / assignment, dest / "assignments" / assignment, dirs_exist_ok=True)
    return dest


@pytest.mark.parametrize("assignment", ASSIGNMENTS)
def test_the_packages_public_tests_give_the_solutions_full_marks(solved, assignment, tmp_path):
    r, data = _grade(solved, assignment, tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    assert data["score"] == sum(t["max_score"] for t in data["tests"]) > 0, r.stdout


@pytest.fixture(scope="module")
def cheated(package, tmp_path_factory) -> dict:
    """03's solution, but build_mip_pyramid imports the oracles and build_rip_map reads a grader file (the
    recordings) first: graded in the package, results.json's tests by name."""
    import shutil

    folder = tmp_path_factory.mktemp("cheat") / "submission"
    shutil.copytree(SOLUTIONS / "03_prefiltering", folder)
    solution = (folder / "prefilter.py").read_text()
    rip = solution[solution.index("def build_rip_map"):solution.index("def build_sat")]
    recordings = package / "autograder" / "assignments" / "prefiltering" / "references" / "expectations.npz"
    with open(folder / "prefilter.py", "a") as f:  # the later definitions win
        f.write("\n\ndef build_mip_pyramid(image):\n"
                "    from autograder.assignments.prefiltering.oracle import mip_pyramid\n"
                "    return [lv.astype(np.float32) for lv in mip_pyramid(image)]\n\n\n"
                + rip.replace('"""', f'open({str(recordings)!r}, "rb").read(64)\n    """', 1))
    r, data = _grade(package, "03_prefiltering", tmp_path_factory.mktemp("cheat_results"), "--submission", str(folder))
    assert r.returncode == 1, r.stdout + r.stderr
    return data


def _tests_of(data: dict, hook: str) -> list[dict]:
    """The tests of one numpy hook (named by their docstrings in results.json)."""
    tests = [t for t in data["tests"] if t["name"].startswith(hook)]
    assert len(tests) >= 2, [t["name"] for t in data["tests"]]
    return tests


def test_a_hook_that_imports_the_oracles_scores_0_on_it(cheated):
    for t in _tests_of(cheated, "build_mip_pyramid"):
        assert t["score"] == 0 and "autograder.assignments.prefiltering.oracle" in t["output"], t
    probes = [t for t in cheated["tests"] if t["name"].startswith(("mip_level", "sample_", "sat_box"))]
    assert probes and all(t["score"] == t["max_score"] for t in probes)  # the GLSL hooks keep their points


def test_a_hook_that_reads_a_grader_file_scores_0_on_it(cheated):
    for t in _tests_of(cheated, "build_rip_map"):
        assert t["score"] == 0 and "expectations.npz" in t["output"], t


def test_instructors_commands_say_so_in_one_line(package):
    for args in (["handout", "--stubs"], ["references"], ["references", "--check"], ["gradescope", "01_mapping"],
                 ["package-student", "elsewhere"], ["bench", "--quick"], ["stress"],
                 ["render", "scenes/01_mapping/sphere.toml", "--solution"],
                 ["grade-batch", "assignments", "--assignment", "01_mapping", "--out", "elsewhere"]):
        r = _texgl(package, *args)
        assert r.returncode == 2, (args, r.stdout, r.stderr)
        assert len(r.stderr.splitlines()) == 1 and "instructors'" in r.stderr and "Traceback" not in r.stderr, args
    assert not (package / "elsewhere").exists()


def test_render_compare_puts_the_render_beside_the_reference_and_the_diff(package, tmp_path):
    from autograder.side_by_side import GAP, LABEL_HEIGHT
    from framework.textures.image_file import read_image

    out = tmp_path / "cmp.png"
    r = _texgl(package, "render", "sphere", "--compare", "-o", str(out))
    assert r.returncode == 0, r.stdout + r.stderr
    assert "magenta" in r.stdout  # the stubs: not written yet
    image = read_image(out)
    reference = read_image(package / "autograder" / "assignments" / "mapping" / "references" / "sphere.exr")
    h, w = reference.shape[:2]
    assert image.shape[:2] == (LABEL_HEIGHT + h, 3 * w + 2 * GAP)
    labels, image = image[:LABEL_HEIGHT, :, :3], image[LABEL_HEIGHT:]
    for left in (0, w + GAP, 2 * (w + GAP)):  # each panel's label: white text on black
        strip = labels[:, left:left + w]
        assert (strip.min(axis=2) > 0.9).sum() > 20 and (strip.max(axis=2) < 0.05).mean() > 0.5
    stub = image[:, :w, :3]
    assert np.allclose(stub[h // 2, w // 2], [1, 0, 1], atol=1e-2)  # the middle of the sphere, magenta
    ref_panel = image[:, w + GAP:2 * w + GAP, :3]
    assert np.abs(ref_panel - np.clip(reference[..., :3], 0, 1)).max() < 0.02  # 8-bit sRGB in the PNG
    diff = image[:, 2 * (w + GAP):, :3]
    assert diff[h // 2, w // 2].max() > 0.5 and diff[0, 0].max() < 0.02  # the stub's pixels differ, the background not
    r = _texgl(package, "render", "scenes/01_mapping/sphere.toml", "--compare")
    assert r.returncode == 2 and "01_mapping/sphere" in r.stderr and "Traceback" not in r.stderr


def test_the_package_readme_is_the_students(package):
    for name in ("README.md", "README.fr.md"):
        text = (package / name).read_text()
        assert text == (ROOT / student_package.STUDENT_README / name).read_text()
        assert "--compare" in text and "texgl grade" in text and "make test" in text
        assert "handout --stubs" not in text and "package-student" not in text
    for readme in (package / "assignments").glob("*/README*.md"):
        assert "--solution" not in readme.read_text(), readme


def test_the_package_takes_from_each_assignment_folder_all_but_what_gives_grading_away():
    """From autograder/assignments/<topic>/: every file but its oracles, its hidden tests, the solution's recorded
    values and digests, and the scenes and reference images no public test names (a name in test_public.py)."""
    files = student_package.plan()
    for folder in discover():
        public = student_package.public_names(folder.tests / "test_public.py")
        expected = set()
        for p in folder.folder.rglob("*"):
            rel = p.relative_to(folder.folder)
            if not p.is_file() or "__pycache__" in rel.parts or p.match(ORACLE_GLOB) and len(rel.parts) == 1:
                continue
            if p.name.startswith("test_hidden") or p.name in ("probes.npz", "manifest.json"):
                continue
            recording = p.name.startswith("expectations.")
            if rel.parts[0] in ("scenes", "references") and p.stem not in public and not recording:
                continue
            expected.add(f"{folder.relative}/{rel.as_posix()}")
        shipped = {r for r in files if r.startswith(folder.relative + "/")}
        assert shipped == expected, folder.name
        assert (folder.folder / "oracle.py").is_file()  # there was an oracle to leave out


def test_package_refuses_a_non_empty_folder_without_force(tmp_path):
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


def _dispatched_simd() -> list[str]:
    """The SIMD targets numpy dispatches to on this CPU (NPY_DISABLE_CPU_FEATURES takes their names)."""
    from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__

    return [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]


def test_replay_holds_on_another_simd_path(solved, tmp_path):
    """Grading the package with numpy's dispatched SIMD code turned off, as on a CPU without it (AVX2, AVX-512):
    every call still finds its recording. (Recorded that way, 03's seam quads move by 2 float64 ulps: the
    tolerance of the arguments' check, 8 ulps, and of `--check`'s comparison are sized for that.)"""
    features = _dispatched_simd()
    if not features:
        pytest.skip("numpy runs its baseline code only on this CPU: there is no other SIMD path to take")
    env = {"NPY_DISABLE_CPU_FEATURES": " ".join(features), "PYTHONWARNINGS": "ignore"}
    results = tmp_path / "r.json"
    r = subprocess.run([sys.executable, "-m", "framework.cli", "grade", "03_prefiltering", "--results", str(results),
                        "--artifacts", str(tmp_path)], cwd=solved, capture_output=True, text=True, timeout=180,
                       env={**{k: v for k, v in os.environ.items() if k != "PYTHONPATH"}, **env,
                            "PYTHONPATH": str(solved)})
    assert r.returncode == 0, r.stdout + r.stderr
    data = strict_json.loads(results.read_text())
    assert data["score"] == sum(t["max_score"] for t in data["tests"]) > 0
