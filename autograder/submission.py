"""What a submission is: the expected hook files of a folder, read without trusting anything in it.

The grader may run as root, and the folder is the student's: every entry is `lstat`ed, only regular files are
opened (O_NOFOLLOW | O_NONBLOCK: a symlink to /proc/kmsg or a FIFO can neither redirect nor block the read),
fstat'ed again, and read up to MAX_FILE bytes. Only the hook files the assignments expect are taken, by their
exact names (framework/hookspec.py); anything else is named in the notes and never used, and nothing is ever
taken from `assignments/` instead: a missing file fails the tests that need it, with the expected names.
A student GLSL file may not contain `#line`, `#extension` or `#version`, nor `#include` other than of the
framework's public support pieces by name (`#include "prefilter_support.glsl"`, as 03's stub does): the
framework composes the shader (version, includes, line numbers) itself, and any other include would reach files
outside the submission, and quote them back in the compiler's message.
"""

from __future__ import annotations

import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path

from autograder.names import shown
from framework.hookspec import HOOKS, PYTHON_HOOKS

MAX_FILE = 1 << 20  # a hook file over 1 MiB is not a hook file
MAX_NOTES = 20
# hook file name → its assignment (names are unique across assignments)
EXPECTED: dict[str, str] = {**{s.file: s.assignment for s in HOOKS.values()},
                            **{h.split("/")[1]: h.split("/")[0] for h in PYTHON_HOOKS.values()}}
_DIRECTIVE = re.compile(r"^[ \t]*#[ \t]*(include|line|extension|version)\b")
_SUPPORT_INCLUDE = re.compile(r'^[ \t]*#[ \t]*include[ \t]+"([a-z_]+_support\.glsl)"[ \t]*$')
PIECES = Path(__file__).resolve().parent.parent / "framework" / "shaders" / "glsl"
_KINDS = {stat.S_IFLNK: "a symbolic link", stat.S_IFIFO: "a FIFO", stat.S_IFCHR: "a character device",
          stat.S_IFBLK: "a block device", stat.S_IFSOCK: "a socket", stat.S_IFDIR: "a folder"}


def expected_files(assignment: str) -> list[str]:
    return sorted(name for name, a in EXPECTED.items() if a == assignment)


@dataclass(frozen=True)
class Submission:
    files: dict[str, str]  # the usable hook files: name → text
    problems: dict[str, str] = field(default_factory=dict)  # expected name → why it cannot be used
    notes: tuple[str, ...] = ()  # entries not used, each named with the reason
    origin: str = "<files>"  # the folder, as messages name it

    def reason(self, name: str) -> str | None:
        """Why hook file `name` cannot be used (refused, too large, missing), or None when it can."""
        if name in self.files:
            return None
        if name in self.problems:
            return self.problems[name]
        assignment = EXPECTED.get(name, "")
        near = [n for n in self.notes if n.split(":")[0].lower().endswith(name.lower())]
        return (f"{name} is missing from the submission (expected for {assignment}: "
                f"{', '.join(expected_files(assignment))})" + (f"; found {near[0]}" if near else ""))


def check_glsl(name: str, text: str) -> str | None:
    """The first forbidden preprocessor directive, as "name:line: why", or None. Backslash-newline joins
    lines in GLSL's preprocessor, so a directive cannot hide across one."""
    lines = text.split("\n")
    k = 0
    while k < len(lines):
        start, line = k, lines[k]
        while line.endswith("\\") and k + 1 < len(lines):
            k += 1
            line = line[:-1] + lines[k]
        m = _DIRECTIVE.match(line)
        support = _SUPPORT_INCLUDE.match(line)
        if m and not (support and (PIECES / support[1]).is_file()):
            return (f"{name}:{start + 1}: #{m[1]} is not allowed in a hook file (the framework sets the version and "
                    "composes the includes itself; a hook may include only a support piece by name, such as "
                    '#include "prefilter_support.glsl")')
        k += 1
    return None


def _check_text(name: str, data: bytes) -> tuple[str | None, str | None]:
    """(text, None) for a usable file, (None, reason) otherwise."""
    if len(data) > MAX_FILE:
        return None, f"{name} is over the {MAX_FILE >> 10} KiB limit for a hook file: not loaded"
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        return None, f"{name} is not UTF-8 text (byte {error.start}): not loaded"
    if "\0" in text:
        return None, f"{name} contains a NUL byte: not loaded"
    if name.endswith(".glsl"):
        refused = check_glsl(name, text)
        if refused:
            return None, refused
    return text, None


def _unexpected(name: str) -> str | None:
    """The note for an entry that is not an expected hook file: a near miss or another code file is named;
    the rest (a README, a dotfile) is ignored without a word."""
    base = re.split(r"[\\/]", name)[-1]
    close = [n for n in EXPECTED if n.lower() == base.lower()]
    if close:
        return f"{name}: not a hook file name (expected {close[0]}; names are exact, in the top folder)"
    if name.endswith((".glsl", ".py")) and not name.startswith("."):
        return f"{name}: not a hook file of any assignment (ignored)"
    return None


def _read_entry(dir_fd: int, name: str) -> tuple[str | None, str | None]:
    st = os.lstat(name, dir_fd=dir_fd)
    if not stat.S_ISREG(st.st_mode):
        return None, f"{name} is {_KINDS.get(stat.S_IFMT(st.st_mode), 'not a regular file')}: refused, not followed"
    if st.st_size > MAX_FILE:
        return None, f"{name} is {st.st_size} bytes, over the {MAX_FILE >> 10} KiB limit for a hook file: not loaded"
    fd = os.open(name, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_NOCTTY, dir_fd=dir_fd)
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):  # swapped between lstat and open
            return None, f"{name} is not a regular file: refused"
        chunks, got = [], 0
        while got <= MAX_FILE:
            chunk = os.read(fd, MAX_FILE + 1 - got)
            if not chunk:
                break
            chunks.append(chunk)
            got += len(chunk)
    finally:
        os.close(fd)
    return _check_text(name, b"".join(chunks))


def read_folder(folder: Path) -> Submission:
    """The hook files of a submission folder (top level only, exact names)."""
    dir_fd = os.open(folder, os.O_RDONLY | os.O_DIRECTORY)
    files, problems, notes = {}, {}, []
    try:
        for name in sorted(os.listdir(dir_fd)):
            if name not in EXPECTED:
                notes += filter(None, [_unexpected(shown(name))])  # a name that is not UTF-8, escaped
                continue
            try:
                text, problem = _read_entry(dir_fd, name)
            except OSError as error:
                text, problem = None, f"{name} cannot be read ({error.strerror}): refused"
            if text is not None:
                files[name] = text
            else:
                problems[name] = problem
    finally:
        os.close(dir_fd)
    return Submission(files, problems, tuple(notes[:MAX_NOTES]), str(folder))


def from_files(files: dict[str, str], origin: str = "<files>") -> Submission:
    """A submission given as texts (the grader's tests, references): the same names and contents checks."""
    good, problems, notes = {}, {}, []
    for name, text in sorted(files.items()):
        if name not in EXPECTED:
            notes += filter(None, [_unexpected(name)])
            continue
        text, problem = _check_text(name, text.encode("utf-8", errors="replace"))
        if text is not None:
            good[name] = text
        else:
            problems[name] = problem
    return Submission(good, problems, tuple(notes[:MAX_NOTES]), origin)
