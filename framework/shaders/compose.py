"""The include step: a shader is a list of named `.glsl` pieces, whose `#include "name"` lines pull in more.

Each piece gets its own GLSL source-string number; `#line 1 N` before it and `#line K M` after it keep the
numbers true (GLSL 4.50 §3.4: after `#line L S`, the next line is line L of source string S). The table of
numbers to files turns the driver's log back into "file:line: message", quoting the line when it is a hook
file's (never a framework piece's); an error placed in the framework's code is traced back to the hook file
behind it (blame.py). Every hook file is checked first as the compiler will read it (hook_source.py).

Mesa keeps the source-string number only for syntax errors: semantic errors ("`x' undeclared") come back as
string 0 with the right line. So the line numbers carry the piece too: piece N's line L is emitted as line
N * LINE_STRIDE + L, and `locate` takes the piece from the line when it is that large.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from framework.errors import TexglError
from framework.shaders.blame import blame, fallback
from framework.shaders.hook_source import INCLUDE_LINE, PIECES, check, quoted, source_lines, spans, support_piece
from framework.shaders.loop_guard import guard_loops

UNIT_PIECES = Path(__file__).parent.parent / "features"  # "bump/height.glsl": a feature unit's own piece
LINE_STRIDE = 100_000  # a piece has fewer lines than this
# a framework piece's name: within glsl/, or one folder down in features/ (never a path that leaves them)
_PIECE_NAME = re.compile(r"[a-z0-9_]+\.glsl")
_UNIT_PIECE_NAME = re.compile(r"[a-z0-9_]+/[a-z0-9_]+\.glsl")
# Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error C1008: ..."; AMD/others: "ERROR: 0:12: ..."
_LOG_LINE = [
    re.compile(r"^(?P<src>\d+):(?P<line>\d+)\(\d+\):\s*(?:preprocessor )?(?P<kind>error|warning)[^:]*:(?P<msg>.*)$"),
    re.compile(r"^(?P<src>\d+)\((?P<line>\d+)\)\s*:\s*(?P<kind>error|warning)[^:]*:\s*(?P<msg>.*)$"),
    re.compile(r"^(?P<kind>ERROR|WARNING):\s*(?P<src>\d+):(?P<line>\d+):\s*(?P<msg>.*)$"),
]
_UNPLACED = re.compile(r"^error:\s*(.*)$")  # Mesa's linker: "error: unresolved reference to function `f'"


class ShaderError(TexglError):
    """A GLSL compile or link error, reported against the piece's file and line."""


@dataclass
class Source:
    """Composed GLSL text and the files behind its source-string numbers (index = number).

    `hooks` holds the lines of the pieces that came from `search` (a hook folder's files): the only pieces whose
    lines a message quotes, and the ones an error in the framework's code after them is traced back to.
    `order` is the composed text's run of (piece number, first line, last line), in order.
    """

    text: str
    files: list[Path] = field(default_factory=list)
    hooks: dict[int, list[str]] = field(default_factory=dict)
    order: list[tuple[int, int, int]] = field(default_factory=list)

    def locate(self, log: str) -> list[tuple[Path | None, int, str]]:
        """(file, line, message) for each error line of a driver's log."""
        found = []
        for raw in log.splitlines():
            for pattern in _LOG_LINE:
                m = pattern.match(raw.strip())
                if m and m["kind"].lower() == "error":
                    src, line = int(m["src"]), int(m["line"])
                    if line > LINE_STRIDE:
                        src, line = divmod(line, LINE_STRIDE)
                    path = self.files[src] if src < len(self.files) else None
                    if m["msg"].startswith("    ") and found:  # Mesa's list of candidates, one per line
                        found[-1] = (*found[-1][:2], f"{found[-1][2]} {m['msg'].strip()}")
                    else:
                        found.append((path, line, m["msg"].strip()))
                    break
            else:
                m = _UNPLACED.match(raw.strip())  # a link error has no position
                if m:
                    found.append((None, 0, m[1]))
        return found

    def explain(self, log: str, stage: str) -> ShaderError:
        """A ShaderError naming the first failing file and line, quoting it when it is a hook file's."""
        located = self.locate(log)
        # an error in the framework's code that no name of a hook file explains is shown only when it is the
        # first: after a first error, it is most often the compiler's follow-on ("texgl_out(error)")
        errors = [blame(self, *e) or fallback(self, *e) for e in located[:1]]
        errors += [traced for e in located[1:] if (traced := blame(self, *e))]
        if not errors:
            return ShaderError(f"{stage} shader failed to compile:\n{log.strip()}")
        lines = []
        for path, line, msg in errors[:5]:
            number = self.files.index(path) if path in self.files else -1
            quote = ""
            if number in self.hooks:  # from the line Mesa names to the last it spans (a join, a block comment)
                quote = quoted(self.hooks[number], line, spans("\n".join(self.hooks[number])).get(line, line))
            lines.append(f"{path or '<generated>'}{f':{line}' if line else ''}: {msg}{quote}")
        first_path, first_line, _ = errors[0]
        return ShaderError(f"{stage} shader error\n" + "\n".join(lines), file=first_path,
                           where=f"line {first_line}" if first_line else None)


def compose(pieces: list[str], *, defines: dict[str, str] | None = None,
            search: dict[str, Path] | None = None, version: str = "450 core") -> Source:
    """`#version`, the `#define`s, then each piece (a name under glsl/, a feature unit's "unit/piece.glsl" under
    framework/features/, or a name in `search`) with its includes.

    `search` maps names to hook files, outside glsl/: a hook folder's files, `hooks/mapping.glsl` say. Each is
    checked as framework/shaders/hook_source.py says (read as the compiler reads it) and may include only a
    framework support piece; their loops are guarded
    (framework/shaders/loop_guard.py). A piece included twice is emitted once, as with include guards.
    """
    source = Source(text="")
    out = [f"#version {version}"] + [f"#define {k} {v}" for k, v in sorted((defines or {}).items())]
    seen: set[Path] = set()
    hook_files = {path.resolve() for path in (search or {}).values()}

    def resolve(name: str, parent: Path | None, line: int) -> Path:
        if name in (search or {}):
            path = search[name]
        elif _PIECE_NAME.fullmatch(name):
            path = PIECES / name
        elif _UNIT_PIECE_NAME.fullmatch(name):
            path = UNIT_PIECES / name
        else:
            raise ShaderError(f'#include "{name}": not the name of a shader piece', file=parent,
                              where=f"line {line}" if parent else None)
        if not path.is_file():
            raise ShaderError(f'#include "{name}": no such shader piece', file=parent,
                              where=f"line {line}" if parent else None)
        return path.resolve()

    def read(path: Path) -> tuple[list[str], list[str]]:
        try:
            text = path.read_bytes().decode("utf-8")
        except (OSError, UnicodeDecodeError) as error:
            raise ShaderError(f"cannot read shader piece: {error}", file=path) from None
        lines = source_lines(text)
        if len(lines) >= LINE_STRIDE:
            raise ShaderError(f"{len(lines)} lines; a shader piece has at most {LINE_STRIDE - 1}", file=path)
        if path not in hook_files:
            return lines, lines
        problem = check(text)
        if problem:
            raise ShaderError(problem.message + quoted(lines, problem.line), file=path, where=f"line {problem.line}")
        return source_lines(guard_loops(text)), lines  # the guard keeps every line where it was

    def emit(path: Path, stack: tuple[Path, ...]) -> None:
        seen.add(path)
        number = len(source.files)
        source.files.append(path)
        lines, own = read(path)
        if path in hook_files:
            source.hooks[number] = own  # the student's lines as written, for quoting
        offset = number * LINE_STRIDE
        out.append(f"#line {offset + 1} {number}")
        first = 1
        for i, text in enumerate(lines, start=1):
            m = INCLUDE_LINE.match(text)
            if not m:
                out.append(text)
                continue
            if path in hook_files and not support_piece(m[1]):  # the check refuses it; kept as a guard
                raise ShaderError(f'#include "{m[1]}": a hook file includes only support pieces', file=path,
                                  where=f"line {i}")
            source.order.append((number, first, i - 1))
            child = resolve(m[1], path, i)
            if child in stack:
                raise ShaderError(f'#include "{m[1]}" includes itself', file=path, where=f"line {i}")
            if child not in seen:
                emit(child, stack + (child,))
            out.append(f"#line {offset + i + 1} {number}")
            first = i + 1
        source.order.append((number, first, len(lines)))

    for name in pieces:
        path = resolve(name, None, 0)
        if path not in seen:
            emit(path, (path,))
    source.text = "\n".join(out) + "\n"
    return source
