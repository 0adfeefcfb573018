"""Where hook files come from: a student's folder, the solutions, or the assignment's stubs.

A plan names hooks as "assignment/file" (`01_mapping/mapping.glsl`). `--hooks DIR` takes the files DIR has;
`--solution` takes `solutions/`; otherwise the student version in `assignments/` is used.
"""

from __future__ import annotations

from pathlib import Path

from framework.errors import TexglError

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENTS = ROOT / "assignments"
SOLUTIONS = ROOT / "solutions"


def resolver(hooks_dir: Path | None = None, solution: bool = False):
    """A function "assignment/file" → Path, for `Resources`."""
    if hooks_dir is not None and not hooks_dir.is_dir():
        raise TexglError(f"hook folder not found (resolved to {hooks_dir.resolve()})", where="--hooks")
    base = SOLUTIONS if solution else ASSIGNMENTS

    def resolve(hook: str) -> Path:
        assignment, name = hook.split("/")
        if hooks_dir is not None and (hooks_dir / name).is_file():
            return hooks_dir / name
        path = base / assignment / name
        if not path.is_file():
            raise TexglError(f"hook file {hook} not found (resolved to {path})")
        return path

    return resolve
