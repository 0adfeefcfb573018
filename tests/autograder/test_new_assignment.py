"""docs/adding-an-assignment.md, followed step by step in a copy of the repository: a tiny assignment, 08_tint
(one GLSL hook, tint(c) = c / 2; one probe test; one render, through a feature unit of its own), gets its stubs
from `texgl handout --stubs`, its references from `texgl references 08_tint`, and `texgl grade` gives its solution
full marks and its stub zero. Nothing but the page's four places is written: the solution, the assignment folder,
the demo scenes, one feature unit (and its line in FEATURES)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from framework import strict_json
from framework.hooks import ROOT

pytestmark = pytest.mark.gl

COPIED = ["pyproject.toml", "framework", "autograder", "scenes"]  # what grading runs from; no other assignment needed
SOLUTION = """\
// 08_tint: a colour at half its intensity (a tiny assignment: docs/adding-an-assignment.md).
vec3 tint(vec3 colour) {
    // BEGIN SOLUTION
    // TODO: return the colour at half its intensity.
    // STUB: return TEXGL_TODO(vec3(0.0));
    return 0.5 * colour;
    // END SOLUTION
}
"""
README = "# 08_tint\n\nWrite `tint(colour)` in `tint.glsl`: the colour at half its intensity, `colour / 2`.\n"
README_FR = "# 08_tint\n\nÉcrire `tint(colour)` dans `tint.glsl` : la couleur à la moitié de son intensité.\n"
TABLE = """\
name = "08_tint"

[[glsl]]
name = "tint"
file = "tint.glsl"
call = "tint(texgl_arg(0).xyz)"
args = ["colour"]
returns = "vec3"
width = 3
"""
ORACLE = '''\
"""08_tint's oracle, float64: c / 2, within float32's rounding of the product (exact: a power of two)."""

import numpy as np

from framework.oracles.expect import Expectation


def expect_tint(colour) -> Expectation:
    value = np.asarray(colour, np.float64)[:, :3] * 0.5
    return Expectation(value=value, low=value, high=value, components=("r", "g", "b"))
'''
PUBLIC = '''\
import numpy as np
import pytest

from autograder import oracles
from autograder.rules import CONTINUOUS

oracle = oracles.load("tint")


@pytest.mark.points(2)
def test_tint(probe, expect):
    """tint on HDR colours, zero and negative ones"""
    c = np.random.default_rng(8).uniform(-2.0, 8.0, (64, 3)).astype(np.float32)
    expect("tint", oracle.expect_tint(c), probe("tint", c), {"colour": c}, default_hint="tint(c) = c / 2")


@pytest.mark.points(2)
def test_plane(render, compare_images):
    """the unlit plane, its colour tinted"""
    compare_images("plane", render("plane"), CONTINUOUS)
'''
HIDDEN = '''\
import numpy as np
import pytest

from autograder import oracles

oracle = oracles.load("tint")


@pytest.mark.points(1)
def test_tint_far(probe, expect):
    c = np.array([[1e30, -1e-30, 0.0], [3e38, 1.0, -0.0]], np.float32)
    expect("tint", oracle.expect_tint(c), probe("tint", c), {"colour": c}, default_hint="tint(c) = c / 2")
'''
SCENE = """\
assignment = "08_tint"
size = [32, 32]
camera = { eye = [0.0, -2.5, 2.0] }
[[objects]]
shape = "plane"
material = { shading = "unlit", colour = [0.8, 0.6, 0.4] }
"""
UNIT = '''\
"""08_tint's unit: every object of a scene of 08_tint, its base colour through the student's tint()."""

from framework.features.base import Feature, Part


class Tint(Feature):
    name = "tint"

    def draw(self, obj, index, scene, plan):
        if scene.assignment != "08_tint":
            return None
        return Part(pieces=["tint/tint_albedo.glsl"], hooks=["08_tint/tint.glsl"])
'''
PIECE = '#include "hooks/tint.glsl"\n#define TEXGL_ALBEDO(albedo) tint(albedo)\n'


def _write(root: Path, rel: str, text: str) -> None:
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def _texgl(root: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**{k: v for k, v in os.environ.items() if k != "PYTHONPATH"}, "PYTHONPATH": str(root)}
    return subprocess.run([sys.executable, "-m", "framework.cli", *args], cwd=root, env=env, capture_output=True,
                          text=True, timeout=600)


@pytest.fixture(scope="module")
def repo(tmp_path_factory) -> Path:
    """A copy of the repository with 08_tint added by the page's steps, its stubs and references made."""
    root = tmp_path_factory.mktemp("new_assignment")
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    for rel in COPIED:
        if (ROOT / rel).is_dir():
            shutil.copytree(ROOT / rel, root / rel, ignore=ignore)
        else:
            shutil.copy(ROOT / rel, root / rel)
    # 1. the solution
    _write(root, "solutions/08_tint/tint.glsl", SOLUTION)
    _write(root, "solutions/08_tint/README.md", README)
    _write(root, "solutions/08_tint/README.fr.md", README_FR)
    # 2. the assignment's folder
    folder = "autograder/assignments/tint"
    _write(root, f"{folder}/__init__.py", '"""08_tint: what grading knows of it."""\n')
    _write(root, f"{folder}/assignment.toml", TABLE)
    _write(root, f"{folder}/oracle.py", ORACLE)
    _write(root, f"{folder}/tests/test_public.py", PUBLIC)
    _write(root, f"{folder}/tests/test_hidden.py", HIDDEN)
    _write(root, f"{folder}/scenes/plane.toml", SCENE)
    # 3. a demo scene
    _write(root, "scenes/08_tint/plane.toml", SCENE)
    # 4. the render capability: one unit, and its line in FEATURES
    _write(root, "framework/features/tint/__init__.py", UNIT)
    _write(root, "framework/features/tint/tint_albedo.glsl", PIECE)
    features = root / "framework/features/__init__.py"
    text = features.read_text()
    text = text.replace("\nFEATURES: tuple[Feature, ...] = (\n",
                        "from framework.features.tint import Tint\n\nFEATURES: tuple[Feature, ...] = (\n    Tint(),\n")
    features.write_text(text)
    # 5. the commands
    for args in (["handout", "--stubs", "08_tint"], ["references", "08_tint"]):
        r = _texgl(root, *args)
        assert r.returncode == 0, (args, r.stdout[-3000:], r.stderr[-3000:])
    return root


def _grade(repo: Path, tmp_path: Path, *options: str) -> dict:
    results = tmp_path / "results.json"
    r = _texgl(repo, "grade", "08_tint", "--results", str(results), "--artifacts", str(tmp_path / "art"), *options)
    assert r.returncode in (0, 1), r.stdout[-3000:] + r.stderr[-3000:]
    return strict_json.loads(results.read_text())


def test_the_steps_make_stubs_and_references(repo):
    stub = (repo / "assignments/08_tint/tint.glsl").read_text()
    assert "TEXGL_TODO" in stub and "0.5 * colour" not in stub
    assert {p.name for p in (repo / "autograder/assignments/tint/references").iterdir()} >= {
        "plane.exr", "expectations.npz", "expectations.json", "manifest.json"}


def test_the_solution_gets_full_marks(repo, tmp_path):
    results = _grade(repo, tmp_path, "--submission", "solutions/08_tint", "--hidden")
    tests = results["tests"]
    assert len(tests) == 3 and all(t["status"] == "passed" for t in tests), tests  # the hidden test among them
    assert sum(t["score"] for t in tests) == sum(t["max_score"] for t in tests) == 5


def test_the_stub_gets_zero(repo, tmp_path):
    results = _grade(repo, tmp_path)
    tests = results["tests"]
    assert len(tests) == 2 and sum(t["score"] for t in tests) == 0, tests  # the public tests
    assert {t["extra_data"]["texgl_status"] for t in tests} == {"not_implemented"}, tests


def test_the_new_assignment_is_found_by_every_generic_part(repo):
    r = _texgl(repo, "render", "scenes/08_tint/plane.toml", "--solution", "-o", str(repo / "out/plane.png"))
    assert r.returncode == 0, r.stdout + r.stderr
    r = subprocess.run([sys.executable, "-c", textwrap.dedent("""
        from autograder.assignments import names
        from framework import student_package
        files = student_package.plan()
        print(names()[-1], sorted(f for f in files if "assignments/tint" in f))""")], cwd=repo,
        env={**os.environ, "PYTHONPATH": str(repo)}, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("08_tint ")
    shipped = r.stdout
    assert "tests/test_public.py" in shipped and "references/plane.exr" in shipped and "assignment.toml" in shipped
    assert "oracle.py" not in shipped and "test_hidden.py" not in shipped
