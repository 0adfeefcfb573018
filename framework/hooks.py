"""Where hook files come from: a student's folder or zip, the solutions, or the assignment's stubs.

A plan names hooks as "assignment/file" (`01_mapping/mapping.glsl`). `--hooks DIR` takes the hook files of
DIR (a folder or a zip), read as the grader reads a submission (autograder.submission.read_submission: one
wrapping folder, near misses named); a file of an assignment DIR has no file of comes from `assignments/`, said;
`--solution` takes `solutions/`; otherwise the student version in `assignments/` is used.
"""

from __future__ import annotations

import atexit
import shutil
import tempfile
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

from framework.errors import TexglError

ROOT = Path(__file__).resolve().parent.parent
ASSIGNMENTS = ROOT / "assignments"
SOLUTIONS = ROOT / "solutions"


@dataclass(frozen=True)
class HookFolder:
    folder: Path  # the real folder of the hook files (a zip's are written to a temporary one)
    assignments: frozenset[str]  # the assignments it has files of: their hooks must come from it
    notes: tuple[str, ...]  # where the files were found, what was left out
    shown: str  # the folder or zip as the user gave it, for messages


def hook_folder(path: Path, needed: Iterable[str] = ()) -> HookFolder:
    """`--hooks PATH`, checked against the hook files a scene needs (`RenderPlan.hook_files`): each needed file
    of an assignment PATH has files of must be there and usable, and PATH must have some needed file when it has
    none of the others' assignments. TexglError (exit 2) names the file and why, with the near miss if any."""
    from autograder.submission import EXPECTED, SubmissionError, read_submission

    needed = list(dict.fromkeys(needed))
    wanted = {h.split("/")[0] for h in needed}
    try:
        sub = read_submission(path, next(iter(wanted)) if len(wanted) == 1 else None)
    except SubmissionError as error:
        raise TexglError(str(error), where="--hooks") from None
    has = frozenset(EXPECTED[name] for name in (*sub.files, *sub.problems))
    if not has and not needed:  # nothing to check it against (a scene whose hooks its units call at render time)
        raise TexglError("holds no hook file (expected one of: "
                         f"{', '.join(sorted(EXPECTED))})" + "".join(f"; {n}" for n in sub.near.values()),
                         file=path, where="--hooks")
    for hook in needed:
        assignment, name = hook.split("/")
        if assignment in has or not has & wanted:
            reason = sub.reason(name)
            if reason:
                raise TexglError(f"the scene needs {hook}, and {reason}", file=path, where="--hooks")
    folder = sub.folder
    if folder is None:  # a zip: its hook files, as read, in a folder of ours
        folder = Path(tempfile.mkdtemp(prefix="texgl-hooks-"))
        atexit.register(shutil.rmtree, folder, ignore_errors=True)
        for name, text in sub.files.items():
            (folder / name).write_text(text, encoding="utf-8")
    return HookFolder(folder, has, tuple(sub.notes), str(path))


def resolver(hooks_dir: Path | None = None, solution: bool = False,
             hooks: HookFolder | None = None, say: Callable[[str], None] = print) -> Callable[[str], Path]:
    """A function "assignment/file" → Path, for `Resources`: the file in `hooks_dir` (or `hooks.folder`) if it
    is there, else the solutions' or the stubs' own; with `hooks` (--hooks), the files of its assignments must
    be in it, and a file taken from assignments/ instead is said once, through `say`."""
    if hooks is not None:
        hooks_dir = hooks.folder
    if hooks_dir is not None and not hooks_dir.is_dir():
        raise TexglError(f"hook folder not found (resolved to {hooks_dir.resolve()})", where="--hooks")
    base = SOLUTIONS if solution else ASSIGNMENTS
    said: set[str] = set()

    def resolve(hook: str) -> Path:
        assignment, name = hook.split("/")
        if hooks_dir is not None and (hooks_dir / name).is_file():
            return hooks_dir / name
        if hooks is not None and assignment in hooks.assignments:
            raise TexglError(f"the scene needs {hook}, and {name} is not there", file=hooks.shown, where="--hooks")
        path = base / assignment / name
        if not path.is_file():
            raise TexglError(f"hook file {hook} not found (resolved to {path})")
        if hooks is not None and hook not in said:
            said.add(hook)
            say(f"{hook} is taken from assignments/ ({hooks.shown} has no file of {assignment})")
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
