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
    """Load a numpy hook file (`prefilter.py`) by its path, as a fresh module each time its text changes
    (keyed by content: a grader rewrites files faster than modification times tell apart)."""
    import hashlib
    import importlib.util
    import sys

    path = Path(path)
    digest = hashlib.blake2b(path.read_bytes() + str(path.resolve()).encode(), digest_size=12).hexdigest()
    name = f"texgl_hook_{digest}"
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


def call_python(path: Path, function: str, *args, **kwargs):
    """Call one numpy hook; its stub's NotImplementedError becomes `NotImplementedHook`, any other error a
    `TexglError` naming the hook file's own line."""
    module = load_python(path)
    if not hasattr(module, function):
        raise TexglError(f"the hook file has no function {function}()", file=path)
    try:
        return getattr(module, function)(*args, **kwargs)
    except NotImplementedError:
        raise NotImplementedHook(f"{Path(path).name}: {function}() is not implemented") from None
    except Exception as error:  # the student's bug, not the framework's: show their frames only
        frames = _own_frames(error, path)
        listing = "\n".join(f"  line {f.lineno}, in {f.name}: {(f.line or '').strip()}" for f in frames)
        raise TexglError(f"{function}() raised {type(error).__name__}: {error}\n{listing}", file=path,
                         where=f"line {frames[-1].lineno}" if frames else None) from None


def _own_frames(error: BaseException, path: Path) -> list:
    """The traceback's frames that lie in the hook file, outermost first."""
    import traceback

    target = Path(path).resolve()
    return [f for f in traceback.extract_tb(error.__traceback__) if Path(f.filename).resolve() == target]
