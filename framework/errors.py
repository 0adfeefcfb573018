"""Errors a person can act on: each names the file, the key path or line, what was found and what is allowed."""

from __future__ import annotations

import difflib
from pathlib import Path


class TexglError(Exception):
    """Bad input from the user (a scene, an image, a hook, a command line). The CLI exits with code 2."""

    def __init__(self, message: str, *, file: str | Path | None = None, where: str | None = None) -> None:
        self.file = str(file) if file is not None else None
        self.where = where
        self.detail = message
        prefix = ""
        if self.file:
            prefix = self.file + (f": {where}" if where else "") + ": "
        elif where:
            prefix = where + ": "
        super().__init__(prefix + message)


def did_you_mean(word: str, allowed: list[str] | tuple[str, ...]) -> str:
    """' (did you mean "x"?)' when some allowed word is close to `word`, else ''."""
    close = difflib.get_close_matches(word, list(allowed), n=1, cutoff=0.6)
    return f' (did you mean "{close[0]}"?)' if close else ""
