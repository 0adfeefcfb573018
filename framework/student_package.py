"""`texgl package-student DIR`: the student repository, built from this one.

What students need, and nothing that gives the solutions away:
- framework/ (the renderer and the hooks' machinery; framework/oracles/ is the acceptance model, expect.py:
  intervals, periods, messages, no hook's formula); scenes/, assignments/ (the stubs, generated from
  solutions/), pyproject.toml, Makefile, .gitignore, and the student README (en, fr) from
  framework/student_readme/;
- autograder/: the plugin, the worker and sandbox, the reports, schemas/, and from each assignment's folder
  (autograder/assignments/<topic>/) its modules but the oracles (oracle*.py), the PUBLIC tests
  (tests/test_public.py), the scenes they render, the reference images of those scenes only, and the oracles'
  recordings (expectations.npz, expectations.json: what `texgl references` recorded the public tests asking
  the oracles; `autograder.oracles.load` replays them where the folder has no oracle).
Left out: solutions/, tests/ and benchmarks/ (the project's own, which hold solution code and mutants), the
oracles, test_hidden*.py, the scenes and references only hidden tests use, and each assignment's probes.npz and
manifest.json (the solution's recorded probe values, digests of hidden references and of the solution files).

A scene (or reference) is public when its name is a string in the assignment's test_public.py.
texgl in the package runs from the package (`pip install -e .` there, or PYTHONPATH=DIR): `texgl grade`
grades assignments/ with the public tests; `--hidden` says there are none.
"""

from __future__ import annotations

import ast
import shutil
from pathlib import Path

from autograder import recording
from autograder.assignments import ORACLE_GLOB
from framework.errors import TexglError
from framework.hooks import ROOT

TOP_FILES = ["pyproject.toml", "Makefile", ".gitignore"]
TOP_FOLDERS = ["framework", "scenes", "assignments"]  # not docs/: the instructors' measurements
STUDENT_README = "framework/student_readme"  # README.md and README.fr.md: the package's top-level READMEs
SKIP_PARTS = {"__pycache__", ".pytest_cache"}
SKIP_SUFFIXES = {".pyc", ".pyo"}
ASSIGNMENTS = "autograder/assignments"  # a folder per assignment (autograder/assignments/__init__.py)
AUTOGRADER_PRIVATE = {"probes.npz", "manifest.json"}  # per assignment, under references/
RECORDINGS = {recording.NPZ, recording.INDEX}  # per assignment, under references/: public


def _shipped(path: Path) -> bool:
    """No hidden test (and, in an assignment's folder, no oracle: `plan`)."""
    return not path.name.startswith("test_hidden")


def public_names(test_file: Path) -> set[str]:
    """Every string constant of a public test file: the scenes and references it may name."""
    tree = ast.parse(test_file.read_text(), filename=str(test_file))
    return {n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str)}


def plan(root: Path = ROOT) -> dict[str, Path]:
    """relative path in the package → source file."""
    files: dict[str, Path] = {}

    def add_tree(folder: Path, keep=lambda p: True) -> None:
        for p in sorted(folder.rglob("*")):
            rel = p.relative_to(root)
            if (p.is_file() and not SKIP_PARTS & set(rel.parts) and p.suffix not in SKIP_SUFFIXES and keep(p)
                    and _shipped(p)):
                files[rel.as_posix()] = p

    for name in TOP_FILES:
        if (root / name).is_file():
            files[name] = root / name
    for name in TOP_FOLDERS:
        add_tree(root / name, keep=lambda p: not p.is_relative_to(root / STUDENT_README))
    for p in sorted((root / STUDENT_README).glob("README*.md")):
        files[p.name] = p
    ag = root / "autograder"
    folders = root / ASSIGNMENTS
    add_tree(ag, keep=lambda p: not p.is_relative_to(folders))  # the generic parts
    for p in sorted(folders.iterdir()):
        if p.is_file() and p.suffix not in SKIP_SUFFIXES:
            files[p.relative_to(root).as_posix()] = p
    for folder in sorted(q for q in folders.iterdir() if (q / "__init__.py").is_file()):
        public = folder / "tests" / "test_public.py"
        names = public_names(public) if public.is_file() else set()
        parts = ("scenes", "references")
        add_tree(folder, keep=lambda p, f=folder: not any(p.is_relative_to(f / part) for part in parts)
                 and not (p.parent == f and p.match(ORACLE_GLOB)))  # each oracle is a hook's reference
        add_tree(folder / "scenes", keep=lambda p, n=names: p.stem in n)
        add_tree(folder / "references",
                 keep=lambda p, n=names: p.name in RECORDINGS or (p.name not in AUTOGRADER_PRIVATE and p.stem in n))
    return files


def write(dest: Path, force: bool = False, root: Path = ROOT) -> list[str]:
    """Write the student repository into `dest` (created; refused when not empty, unless `force`)."""
    dest = Path(dest)
    resolved = dest.resolve()
    if resolved == root or root.is_relative_to(resolved):
        raise TexglError(f"{dest} is this repository or holds it: give a folder outside it", where="DIR")
    for inside in ("solutions", "assignments", "autograder", "framework", "tests", "scenes"):
        if resolved.is_relative_to(root / inside):
            raise TexglError(f"{dest} is inside {inside}/ of this repository: give a folder outside it", where="DIR")
    if dest.exists() and not dest.is_dir():
        raise TexglError(f"{dest} exists and is not a folder", where="DIR")
    if dest.is_dir() and any(dest.iterdir()) and not force:
        raise TexglError(f"{dest} is not empty: give an empty or new folder, or --force to write over it",
                         where="DIR")
    files = plan(root)
    for rel, src in files.items():
        target = dest / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, target)
    return sorted(files)
