"""An error the compiler reports in the framework's code, traced back to the hook file that caused it.

The framework's pieces compile with the solutions (tests/solutions), so an error placed in them, in a program
with hook files, comes from a hook file: a hook with another signature or name than the framework calls (the
error is at the call), a name of the hook file that the framework's code declares too (at the framework's
declaration), a macro of the hook file that rewrites the framework's code (its name is on the failing line), or a
hook file whose last declaration is incomplete (the syntax error is at the framework's next token). Unbalanced braces and comments never get
this far: hook_source.check refuses them at their own line.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import TYPE_CHECKING

from framework.hookspec import HOOKS
from framework.shaders.hook_source import directives

if TYPE_CHECKING:
    from framework.shaders.compose import Source

_NAME = re.compile(r"[`'](\w+)")  # Mesa quotes names as `name' (and 'name' in "no function with name 'f'")
_COMMENT = re.compile(r"//.*|/\*.*?\*/")
_DEFINE = re.compile(r"#[ \t]*define[ \t]+(\w+)")


def _first_use(lines: list[str], name: str) -> int:
    """The first line that uses `name` outside a one-line comment, or 0."""
    word = re.compile(rf"\b{re.escape(name)}\b")
    return next((i for i, text in enumerate(lines, 1) if word.search(_COMMENT.sub(" ", text))), 0)


def _macro_used(source: Source, number: int, line: int) -> tuple[int, int, str] | None:
    """(hook piece, line, name) of a hook file's `#define` whose name appears on line `line` of framework piece
    `number`: the macro rewrote the framework's code there (read here, never quoted)."""
    try:
        framework_line = source.files[number].read_text().split("\n")[line - 1]
    except (OSError, IndexError, UnicodeDecodeError):
        return None
    for piece, lines in source.hooks.items():
        for at, text in directives("\n".join(lines)):
            m = _DEFINE.match(text)
            if m and re.search(rf"\b{m[1]}\b", framework_line):
                return piece, at, m[1]
    return None


def _last_code_line(lines: list[str], end: int) -> int:
    """The last line up to `end` with code on it (not only a comment), or `end`."""
    return next((i for i in range(min(end, len(lines)), 0, -1) if _COMMENT.sub("", lines[i - 1]).strip()), end)


def _hook_before(source: Source, number: int, line: int) -> tuple[int, int] | None:
    """(hook piece, its last line there) of the hook text that comes last before line `line` of piece `number`
    in the composed text (a hook file's text before its include of a support piece, say)."""
    last = None
    for piece, first, end in source.order:
        if piece == number and first <= line <= max(first, end):
            return last
        if piece in source.hooks and end >= first:
            last = (piece, end)
    return last


def blame(source: Source, path: Path | None, line: int, message: str) -> tuple[Path | None, int, str] | None:
    """(file, line, message) of one error: its own place when it is in a hook file, the hook file behind it when
    it is in the framework's code and a name or the place tells which (line 0: no line of the file can be
    named), None when nothing does."""
    number = source.files.index(path) if path in source.files else None
    if not source.hooks or number in source.hooks:
        return path, line, message
    for name in _NAME.findall(message):
        for piece, lines in source.hooks.items():
            used = _first_use(lines, name)
            if used:
                return source.files[piece], used, f"{message} (where the framework's code uses {name})"
        for piece in source.hooks:
            spec = HOOKS.get(name)
            if spec and spec.file == source.files[piece].name:
                return source.files[piece], 0, (f"{message}: the framework calls {name}, which this file must "
                                                 "define, with the stub's name and signature")
    macro = _macro_used(source, number, line) if number is not None and line else None
    if macro:
        piece, at, name = macro
        return source.files[piece], at, (f"{message} (this file's #define {name} rewrites the framework's code that "
                                         f"follows it, where {name} is a name too: give the macro a name of your own)")
    prior = _hook_before(source, number, line) if number is not None else None
    if prior is not None and ("syntax error" in message or "preprocessor error" in message):
        piece, end = prior
        return source.files[piece], _last_code_line(source.hooks[piece], end), (
            f"{message} (at the framework's code right after this line: is the declaration complete, a ; missing?)")
    return None


def fallback(source: Source, path: Path | None, line: int, message: str) -> tuple[Path, int, str]:
    """An error in the framework's code that `blame` cannot trace: put on the hook file before it (or the
    first), with no line."""
    number = source.files.index(path) if path in source.files else None
    prior = _hook_before(source, number, line) if number is not None else None
    piece = prior[0] if prior is not None else next(iter(source.hooks))
    return source.files[piece], 0, (f"{message} (in the framework's code that uses this file: a #define of "
                                    "this file, or a global name the framework also declares?)")
