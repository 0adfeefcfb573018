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


class NotImplementedHook(Exception):
    """A numpy hook is still its stub (it raised NotImplementedError)."""


def load_python(path: Path):
    """Load a numpy hook file (`prefilter.py`) by its path, as a fresh module each time it changes."""
    import importlib.util
    import sys

    path = Path(path)
    name = f"texgl_hook_{abs(hash((str(path.resolve()), path.stat().st_mtime_ns)))}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as error:  # a student's syntax or import error: name the file
        raise TexglError(f"cannot load the hook file: {type(error).__name__}: {error}", file=path) from None
    sys.modules[name] = module
    return module


def call_python(path: Path, function: str, *args):
    """Call one numpy hook; its stub's NotImplementedError becomes `NotImplementedHook`."""
    module = load_python(path)
    if not hasattr(module, function):
        raise TexglError(f"the hook file has no function {function}()", file=path)
    try:
        return getattr(module, function)(*args)
    except NotImplementedError:
        raise NotImplementedHook(f"{Path(path).name}: {function}() is not implemented") from None
