"""The include step: a shader is a list of named `.glsl` pieces, whose `#include "name"` lines pull in more.

Each piece gets its own GLSL source-string number; `#line 1 N` before it and `#line K M` after it keep the
numbers true (GLSL 4.50 §3.4: after `#line L S`, the next line is line L of source string S). The table of
numbers to files turns the driver's log back into "file:line: message", with the line quoted.

Mesa keeps the source-string number only for syntax errors: semantic errors ("`x' undeclared") come back as
string 0 with the right line. So the line numbers carry the piece too: piece N's line L is emitted as line
N * LINE_STRIDE + L, and `locate` takes the piece from the line when it is that large.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from framework.errors import TexglError
from framework.shaders.loop_guard import guard_loops

PIECES = Path(__file__).parent / "glsl"
UNIT_PIECES = Path(__file__).parent.parent / "features"  # "bump/height.glsl": a feature unit's own piece
LINE_STRIDE = 100_000  # a piece has fewer lines than this
_INCLUDE = re.compile(r'^\s*#include\s+"([^"]+)"\s*$')
# Mesa: "0:12(5): error: ..."; NVIDIA: "0(12) : error C1008: ..."; AMD/others: "ERROR: 0:12: ..."
_LOG_LINE = [
    re.compile(r"^(?P<src>\d+):(?P<line>\d+)\(\d+\):\s*(?P<kind>error|warning)[^:]*:\s*(?P<msg>.*)$"),
    re.compile(r"^(?P<src>\d+)\((?P<line>\d+)\)\s*:\s*(?P<kind>error|warning)[^:]*:\s*(?P<msg>.*)$"),
    re.compile(r"^(?P<kind>ERROR|WARNING):\s*(?P<src>\d+):(?P<line>\d+):\s*(?P<msg>.*)$"),
]


class ShaderError(TexglError):
    """A GLSL compile or link error, reported against the piece's file and line."""


@dataclass
class Source:
    """Composed GLSL text and the files behind its source-string numbers (index = number)."""

    text: str
    files: list[Path] = field(default_factory=list)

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
                    found.append((path, line, m["msg"].strip()))
                    break
        return found

    def explain(self, log: str, stage: str) -> ShaderError:
        """A ShaderError naming the first failing file and line, quoting it; the whole log follows."""
        errors = self.locate(log)
        if not errors:
            return ShaderError(f"{stage} shader failed to compile:\n{log.strip()}")
        lines = []
        for path, line, msg in errors[:5]:
            quoted = ""
            if path is not None and path.is_file():
                text = path.read_text(errors="replace").splitlines()
                if 1 <= line <= len(text):
                    quoted = f"\n    {line:4d} | {text[line - 1]}"
            lines.append(f"{path or '<generated>'}:{line}: {msg}{quoted}")
        first_path, first_line, _ = errors[0]
        return ShaderError(f"{stage} shader error\n" + "\n".join(lines), file=first_path, where=f"line {first_line}")


def compose(pieces: list[str], *, defines: dict[str, str] | None = None,
            search: dict[str, Path] | None = None, version: str = "450 core") -> Source:
    """`#version`, the `#define`s, then each piece (a name under glsl/, a feature unit's "unit/piece.glsl" under
    framework/features/, or a name in `search`) with its includes.

    `search` maps names to files outside glsl/: a hook folder's files, `hooks/mapping.glsl` say; their loops
    are guarded (framework/shaders/loop_guard.py).
    A piece included twice is emitted once, as with include guards.
    """
    source = Source(text="")
    out = [f"#version {version}"] + [f"#define {k} {v}" for k, v in sorted((defines or {}).items())]
    seen: set[Path] = set()
    guarded = {p.resolve() for p in (search or {}).values()}  # the hook files: their loops are guarded

    def resolve(name: str, parent: Path | None, line: int) -> Path:
        path = (search or {}).get(name) or (UNIT_PIECES / name if "/" in name else PIECES / name)
        if not path.is_file():
            raise ShaderError(f'#include "{name}": no such shader piece ({path})', file=parent,
                              where=f"line {line}" if parent else None)
        return path.resolve()

    def emit(path: Path, stack: tuple[Path, ...]) -> None:
        seen.add(path)
        number = len(source.files)
        source.files.append(path)
        try:
            text = path.read_text()
            lines = (guard_loops(text) if path in guarded else text).splitlines()
        except (OSError, UnicodeDecodeError) as error:
            raise ShaderError(f"cannot read shader piece: {error}", file=path) from None
        if len(lines) >= LINE_STRIDE:
            raise ShaderError(f"{len(lines)} lines; a shader piece has at most {LINE_STRIDE - 1}", file=path)
        offset = number * LINE_STRIDE
        out.append(f"#line {offset + 1} {number}")
        for i, text in enumerate(lines, start=1):
            m = _INCLUDE.match(text)
            if not m:
                out.append(text)
                continue
            child = resolve(m[1], path, i)
            if child in stack:
                raise ShaderError(f'#include "{m[1]}" includes itself', file=path, where=f"line {i}")
            if child not in seen:
                emit(child, stack + (child,))
            out.append(f"#line {offset + i + 1} {number}")

    for name in pieces:
        path = resolve(name, None, 0)
        if path not in seen:
            emit(path, (path,))
    source.text = "\n".join(out) + "\n"
    return source
