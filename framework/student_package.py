"""`texgl package-student DIR`: the student repository, built from this one.

What students need, and nothing that gives the solutions away:
- framework/ (the renderer and the hooks' machinery) without the oracles: of framework/oracles/ only the
  acceptance model (expect.py: intervals, periods, messages; no hook's formula); scenes/, assignments/ (the
  stubs, generated from solutions/), pyproject.toml, Makefile, .gitignore, and the student README (en, fr)
  from framework/student_readme/;
- autograder/: the plugin, the worker and sandbox, the reports, schemas/, and per assignment the PUBLIC tests
  (test_public.py), the scenes they render, the reference images of those scenes only, and the oracles'
  recordings (expectations.npz, expectations.json: what `texgl references` recorded the public tests asking
  the oracles; `autograder.oracles.load` replays them where framework/oracles/ has no oracle).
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
from framework.errors import TexglError
from framework.hooks import ROOT

TOP_FILES = ["pyproject.toml", "Makefile", ".gitignore"]
TOP_FOLDERS = ["framework", "scenes", "assignments"]  # not docs/: the instructors' measurements
STUDENT_README = "framework/student_readme"  # README.md and README.fr.md: the package's top-level READMEs
ORACLES = "framework/oracles/"
ORACLES_SHIPPED = {"framework/oracles/__init__.py", "framework/oracles/expect.py"}  # the acceptance model
SKIP_PARTS = {"__pycache__", ".pytest_cache"}
SKIP_SUFFIXES = {".pyc", ".pyo"}
AUTOGRADER_PRIVATE = {"probes.npz", "manifest.json"}  # per assignment, under references/
RECORDINGS = {recording.NPZ, recording.INDEX}  # per assignment, under references/: public


def _shipped(rel: str) -> bool:
    """framework/oracles/ ships its acceptance model only: no oracle, since each is a hook's reference."""
    return not rel.startswith(ORACLES) or rel in ORACLES_SHIPPED


def _is_hidden_test(path: Path) -> bool:
    return path.name.startswith("test_hidden")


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
                    and _shipped(rel.as_posix())):
                files[rel.as_posix()] = p

    for name in TOP_FILES:
        if (root / name).is_file():
            files[name] = root / name
    for name in TOP_FOLDERS:
        add_tree(root / name, keep=lambda p: not p.is_relative_to(root / STUDENT_README))
    for p in sorted((root / STUDENT_README).glob("README*.md")):
        files[p.name] = p
    ag = root / "autograder"
    for p in sorted(ag.iterdir()):  # the plugin's modules and their folders, not tests/scenes/references yet
        if p.name in ("tests", "scenes", "references") or p.name in SKIP_PARTS:
            continue
        if p.is_file() and p.suffix not in SKIP_SUFFIXES:
            files[p.relative_to(root).as_posix()] = p
        elif p.is_dir():
            add_tree(p)
    tests = ag / "tests"
    for p in sorted(tests.iterdir()):
        if p.is_file():
            files[p.relative_to(root).as_posix()] = p
    for folder in sorted(q for q in tests.iterdir() if q.is_dir() and not q.name.startswith((".", "_"))):
        public = folder / "test_public.py"
        names = public_names(public) if public.is_file() else set()
        add_tree(folder, keep=lambda p: not _is_hidden_test(p))
        add_tree(ag / "scenes" / folder.name, keep=lambda p, n=names: p.stem in n)
        add_tree(ag / "references" / folder.name,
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
