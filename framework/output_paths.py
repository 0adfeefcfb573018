"""Where a command writes: checked before any work, so that a path that cannot be written is one line (exit 2),
said before a grading or a render rather than as a traceback after it."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from framework.errors import TexglError


def _nearest_existing(path: Path) -> Path:
    path = path.absolute()
    while not os.path.lexists(path) and path != path.parent:
        path = path.parent
    return path


def _writable_folder(folder: Path, target: Path, option: str) -> None:
    """`folder` (the nearest existing ancestor of what is to be written) must be a folder one may write in."""
    if not folder.is_dir():
        raise TexglError(f"cannot write {target}: {folder} is a file, not a folder", where=option)
    try:  # a file made and removed at once: access() says yes to root where /proc or a read-only mount says no
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        raise TexglError(f"cannot write {target}: {folder} does not take new files ({error.strerror})",
                         where=option) from None


def check_output_file(path: Path, option: str) -> None:
    """`path` can be written as a file: not a folder, and inside a folder that is (or can be made) writable."""
    if path.is_dir():
        raise TexglError(f"{path} is a folder; {option} takes a file name", where=option)
    _writable_folder(_nearest_existing(path.parent), path, option)


def check_output_folder(path: Path, option: str) -> None:
    """`path` is a writable folder, or one that can be made."""
    if os.path.lexists(path) and not path.is_dir():
        raise TexglError(f"{path} is a file; {option} takes a folder", where=option)
    _writable_folder(_nearest_existing(path), path, option)


def write_failed(path: Path, option: str, error: OSError) -> TexglError:
    """The one line for a write that failed after the checks (a full disk, /proc for root)."""
    return TexglError(f"cannot write {path}: {error.strerror or error}", where=option)
