"""A hook file's GLSL read exactly as the compiler will read it, and what it may contain.

One reading serves the check and the composer, so that the two cannot disagree on what a line is (the hole of
a checker splitting at "\\n" and a composer splitting at every Unicode line end). The composer hands the compiler
these lines joined by "\\n" and nothing else, so the compiler's lines are these lines.

- Line ends: "\\n", and "\\r\\n" read as "\\n". A bare "\\r" is refused: Mesa ends a line there and also reads
  "\\n\\r" as one line end, where an editor sees two, so the line numbers of the messages would not be the
  editor's. Every other control character is refused too, but the tab: Mesa takes "\\f" and "\\v" as spaces
  (so "\\f#include" is a directive), and Python, editors and browsers break lines at "\\v", "\\f",
  "\\x1c"–"\\x1e", "\\x85", U+2028 and U+2029 (those two are refused as well).
- Non-ASCII characters are allowed only in comments (French comments); GLSL's tokens are ASCII (GLSL 4.50 §3.1).
- As in C's translation phases 2–4, which Mesa's preprocessor follows (measured: tests/framework/
  test_hook_source.py compiles each case): a "\\" right before a line end joins the two lines (a "\\" then a
  space does not); then comments become a space, a block comment's line ends included; then a line whose first
  token is "#" is a directive. So `/* ... */ #define` is a directive, and so is `#` at the end of a block comment
  that began on an earlier line; a `// ... \\` comment swallows the next line.
- `#version`, `#extension` and `#line` are refused (the framework sets the version and the line numbers), and
  `#include` but of a framework support piece by name, alone on its line: `#include "prefilter_support.glsl"`.
  moderngl replaces `#include "..."` anywhere in a source (comments included), so that text is refused anywhere
  else too.
- Braces, parentheses and brackets must balance, block comments and `#if`s must end, within the file: otherwise
  the compiler reports the error in the framework's code after it, at a line the student does not have. Nor may
  the last line end in "\\": it would join the framework's next line (its `#line`, say).
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

PIECES = Path(__file__).parent / "glsl"  # the framework's shader pieces (compose.py composes from here)
# the composer's include line (compose.py), and moderngl's include step (`resolve_includes`), which it must
# never reach with text of a hook file
INCLUDE_LINE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([^"]*)"[ \t]*$')
_MODERNGL_INCLUDE = re.compile(r'#include\s+"([^"]+)"')
_SUPPORT = re.compile(r"[a-z_]+_support\.glsl")
_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*([A-Za-z_]\w*)?")
_REFUSED = {"version": "the framework sets the version", "extension": "the framework enables what a hook needs",
            "line": "the framework numbers the lines itself, so that messages name your file"}
_PAIR = {"(": ")", "[": "]", "{": "}"}
_CLOSE = {close: open_ for open_, close in _PAIR.items()}
_OPEN_IF = ("if", "ifdef", "ifndef")


@dataclass(frozen=True)
class Problem:
    line: int  # 1-based, as an editor numbers the file
    message: str


def support_piece(name: str) -> bool:
    """A framework piece a hook may include: a `*_support.glsl` of framework/shaders/glsl/, by its name."""
    return bool(_SUPPORT.fullmatch(name)) and (PIECES / name).is_file()


def source_lines(text: str) -> list[str]:
    """The lines as the compiler gets them from the composer ("\\r\\n" read as "\\n"; the check refuses the rest;
    the line end of the last line ends it, it does not start another)."""
    lines = text.replace("\r\n", "\n").split("\n")
    return lines[:-1] if len(lines) > 1 and lines[-1] == "" else lines


def _character(c: str) -> str:
    name = unicodedata.name(c, "") or {"\x0b": "vertical tab", "\x0c": "form feed",
                                      "\x85": "next line"}.get(c, "control character")
    return f"U+{ord(c):04X} ({name.lower()})"


def _refused_character(c: str) -> bool:
    return (c < " " and c not in "\t\n") or "\x7f" <= c <= "\x9f" or c in "\u2028\u2029"


@dataclass
class _Logical:
    """A logical line: its code (comments as a space, joins removed), each code character's physical line, and
    the physical lines it spans (more than one after a join or across a block comment)."""

    code: list[str]
    lines: list[int]
    first: int
    last: int

    def text(self) -> str:
        return "".join(self.code)

    def directive(self) -> tuple[int, str] | None:
        """(the line of its "#", the directive's name) when this logical line is a directive, else None."""
        code = self.text()
        m = _DIRECTIVE.match(code)
        return (self.lines[code.index("#")], m[1] or "") if m else None


def _joined(text: str) -> list[tuple[str, int]]:
    """C's phase 2: each character with its physical line, every "\\" right before a line end removed with it."""
    out, line, i = [], 1, 0
    while i < len(text):
        if text.startswith("\\\n", i):
            i, line = i + 2, line + 1
            continue
        out.append((text[i], line))
        if text[i] == "\n":
            line += 1
        i += 1
    return out


def _scan(text: str) -> tuple[list[_Logical], Problem | None]:
    """The logical lines (C's phases 2–3), or the first character problem or unterminated comment."""
    chars = _joined(text)
    logical = [_Logical([], [], 1, 1)]
    comment: str | None = None  # None, "//" or "/*"
    opened = 0
    i = 0
    while i < len(chars):
        c, line = chars[i]
        after = chars[i + 1][0] if i + 1 < len(chars) else ""
        logical[-1].last = line
        if _refused_character(c):
            what = ("a bare carriage return (an old Mac line end): save the file with LF (or CRLF) line ends"
                    if c == "\r" else f"the character {_character(c)}: only tabs, spaces and line ends (LF or CRLF)"
                    " are allowed")
            return logical, Problem(line, what)
        i += 1
        if c == "\n":
            if comment == "//":
                comment = None
            if comment is None:
                logical.append(_Logical([], [], line + 1, line + 1))
        elif comment == "/*":
            if c == "*" and after == "/":
                comment = None
                i += 1
                logical[-1].code.append(" ")
                logical[-1].lines.append(line)
        elif comment == "//":
            pass
        elif c == "/" and after in "/*" and after:
            comment, opened = c + after, line
            i += 1
        elif c > "\x7f":
            return logical, Problem(line, f"the character {_character(c)} outside a comment: GLSL code is ASCII "
                                          "(write it in a comment, or in ASCII)")
        else:
            logical[-1].code.append(c)
            logical[-1].lines.append(line)
    if comment == "/*":
        return logical, Problem(opened, "this /* comment is never closed (a */ is missing)")
    return logical, None


def spans(text: str) -> dict[int, int]:
    """first line → last line of each logical line that spans several: Mesa reports an error anywhere in it at
    its first line (measured), so a message quotes all of them."""
    logical, _ = _scan(text.replace("\r\n", "\n"))
    return {ll.first: ll.last for ll in logical if ll.last > ll.first}


def _refused_directive(logical: _Logical, line: int, name: str, raw: list[str]) -> Problem | None:
    """Why directive `name` (on `line`) is refused, if it is (`raw`: the physical lines)."""
    if name in _REFUSED:
        return Problem(line, f"#{name} is not allowed in a hook file ({_REFUSED[name]})")
    if name == "include":
        whole = INCLUDE_LINE.match(raw[line - 1])
        if not (whole and len(set(logical.lines)) == 1 and support_piece(whole[1])):
            return Problem(line, "#include is not allowed in a hook file but of a framework support piece by "
                                 'its name, alone on its line, such as #include "prefilter_support.glsl"')
    return None


def directives(text: str) -> list[tuple[int, str]]:
    """(line of the "#", the logical line) of each directive, as the compiler finds them (for the tests that
    compare this reading with the compiler's); [] when the scan stops at a refused character."""
    logical, problem = _scan(text.replace("\r\n", "\n"))
    if problem and not problem.message.startswith("this /*"):
        return []
    return [(found[0], ll.text().strip()) for ll in logical if (found := ll.directive())]


@functools.lru_cache(maxsize=256)  # a prober composes the same hook file for every probe
def check(text: str) -> Problem | None:
    """The first thing in a hook file's text the framework refuses (see the module's docstring), or None."""
    text = text.replace("\r\n", "\n")
    logical, problem = _scan(text)
    if problem:
        return problem
    raw = text.split("\n")
    last = source_lines(text)
    if last and last[-1].endswith("\\"):  # the composer's next line is the framework's: it would be joined to it
        return Problem(len(last), "this \\ at the end of the file's last line would join it to the framework's "
                                  "next line: remove it")
    consumed = set()  # the physical lines the composer replaces: the allowed includes
    stack: list[tuple[str, int]] = []
    ifs: list[int] = []
    for ll in logical:
        found = ll.directive()
        if found:
            line, name = found
            problem = _refused_directive(ll, line, name, raw)
            if problem:
                return problem
            if name == "include":
                consumed.add(line)
            elif name in _OPEN_IF:
                ifs.append(line)
            elif name in ("else", "elif", "endif") and not ifs:
                return Problem(line, f"#{name} without an #if before it")
            elif name == "endif":
                ifs.pop()
            continue  # a directive's braces (a macro's body) are not the code's
        for c, line in zip(ll.code, ll.lines):
            if c in "([{":
                stack.append((c, line))
            elif c in _CLOSE:
                if not stack:
                    return Problem(line, f"this {c} closes nothing (no {_CLOSE[c]} is open)")
                opener, at = stack.pop()
                if opener != _CLOSE[c]:
                    return Problem(line, f"this {c} comes where the {opener} of line {at} needs its {_PAIR[opener]}")
    if stack:
        opener, at = stack[-1]
        return Problem(at, f"this {opener} is never closed (a {_PAIR[opener]} is missing)")
    if ifs:
        return Problem(ifs[-1], "this #if is never closed (an #endif is missing)")
    for m in _MODERNGL_INCLUDE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        if line not in consumed or "\n" in m[0]:
            return Problem(line, '#include "..." may appear only as an include of a support piece, alone on its '
                                 "line, not even in a comment (moderngl's include step reads it anywhere)")
    return None


def quoted(lines: list[str], line: int, last: int = 0) -> str:
    """Lines `line` to `last` of a hook file (at most 4), as messages quote them: the student's own text only,
    never the framework's."""
    shown = range(line, min(max(line, last), line + 3) + 1) if 1 <= line <= len(lines) else range(0)
    return "".join(f"\n    {k:4d} | {_printable(lines[k - 1])}" for k in shown if k <= len(lines))


def _printable(text: str) -> str:
    """A line as a message shows it: a refused character (a line separator, say) written as its escape."""
    return "".join(f"\\u{ord(c):04x}" if _refused_character(c) else c for c in text)
