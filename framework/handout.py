"""`solutions/` is the one source; the student version in `assignments/` is generated from it.

In a solution file, a block between `BEGIN SOLUTION` and `END SOLUTION` comment lines (`//` in GLSL, `#` in
Python) is replaced by its prompts: the block's `TODO` comment lines are kept, and a `STUB: code` comment line
becomes `code` (default in Python: `raise NotImplementedError`). The solution runs as it is, since prompts
and stubs are comments there. Nested, stray or unclosed markers are errors naming the file and line.

`assignments/` may hold a student's work: a file is only replaced when it is still what the last generation
wrote (its hash is in `.handout.json`), unless `force`.
"""

from __future__ import annotations

import hashlib
import json
import re
from dataclasses import dataclass
from pathlib import Path

from framework.errors import TexglError

COMMENT = {".glsl": "//", ".py": "#"}
DEFAULT_STUB = {".py": 'raise NotImplementedError("TODO")'}
MANIFEST = ".handout.json"
SKIP = {"__pycache__"}


def make_stub(text: str, suffix: str, path: Path) -> str:
    """The student version of one solution file's text."""
    mark = COMMENT.get(suffix)
    if mark is None:
        return text
    begin = re.compile(rf"^(\s*){re.escape(mark)}\s*BEGIN SOLUTION\s*$")
    end = re.compile(rf"^\s*{re.escape(mark)}\s*END SOLUTION\s*$")
    todo = re.compile(rf"^\s*{re.escape(mark)}\s*TODO\b")
    stub = re.compile(rf"^\s*{re.escape(mark)}\s*STUB:\s?(.*)$")
    out: list[str] = []
    opened: int | None = None  # line of the open BEGIN
    indent, prompts, code = "", [], []
    for number, line in enumerate(text.splitlines(keepends=True), start=1):
        if begin.match(line):
            if opened is not None:
                raise TexglError(f"BEGIN SOLUTION inside the block opened at line {opened}", file=path, where=f"line {number}")
            opened, indent, prompts, code = number, begin.match(line)[1], [], []
        elif end.match(line):
            if opened is None:
                raise TexglError("END SOLUTION without a BEGIN SOLUTION before it", file=path, where=f"line {number}")
            if not code and suffix in DEFAULT_STUB:
                code = [DEFAULT_STUB[suffix]]
            out.extend(prompts + [f"{indent}{c}\n" for c in code])
            opened = None
        elif opened is not None:
            if todo.match(line):
                prompts.append(line)
            elif stub.match(line):
                code.append(stub.match(line)[1].rstrip())
        else:
            out.append(line)
    if opened is not None:
        raise TexglError("BEGIN SOLUTION is never closed by END SOLUTION", file=path, where=f"line {opened}")
    return "".join(out)


BINARY = {".png", ".exr", ".jpg", ".jpeg", ".hdr", ".tif", ".tiff"}  # copied byte for byte (README images)


@dataclass(frozen=True)
class Handout:
    files: dict[str, str | bytes]  # relative path → generated text (bytes for a binary file), for one assignment


def generate(solution_dir: Path) -> Handout:
    files: dict[str, str | bytes] = {}
    for path in sorted(solution_dir.rglob("*")):
        if path.is_file() and not SKIP.intersection(path.parts):
            rel = path.relative_to(solution_dir).as_posix()
            if path.suffix.lower() in BINARY:
                files[rel] = path.read_bytes()
            else:
                files[rel] = make_stub(path.read_text(), path.suffix, path)
    return Handout(files)


def _read(path: Path, like: str | bytes) -> str | bytes:
    return path.read_bytes() if isinstance(like, bytes) else path.read_text()


def _digest(text: str | bytes) -> str:
    return hashlib.sha256(text if isinstance(text, bytes) else text.encode()).hexdigest()


def stale(solution_dir: Path, assignment_dir: Path) -> list[str]:
    """Files of the assignment that differ from what the solutions generate (missing ones included)."""
    handout = generate(solution_dir)
    found = []
    for rel, text in handout.files.items():
        target = assignment_dir / rel
        if not target.is_file() or _read(target, text) != text:
            found.append(rel)
    return found


def write(solution_dir: Path, assignment_dir: Path, force: bool = False) -> list[str]:
    """Write the handout; refuse (naming them) files a person changed since the last generation."""
    handout = generate(solution_dir)
    manifest_path = assignment_dir / MANIFEST
    manifest = json.loads(manifest_path.read_text()) if manifest_path.is_file() else {}
    edited = []
    for rel in handout.files:
        target = assignment_dir / rel
        if target.is_file() and not force:
            current = _digest(_read(target, handout.files[rel]))
            if current != manifest.get(rel) and _read(target, handout.files[rel]) != handout.files[rel]:
                edited.append(rel)
    if edited:
        raise TexglError("these files were changed since they were generated, and would be overwritten: "
                         + ", ".join(edited) + " (use --force to replace them)", file=assignment_dir)
    written = []
    for rel, text in handout.files.items():
        target = assignment_dir / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        if not target.is_file() or _read(target, text) != text:
            target.write_bytes(text) if isinstance(text, bytes) else target.write_text(text)
            written.append(rel)
    manifest_path.write_text(json.dumps({rel: _digest(t) for rel, t in handout.files.items()}, indent=1, sort_keys=True) + "\n")
    return written
