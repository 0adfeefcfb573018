"""What a submission is: the expected hook files of a folder or a zip, read without trusting anything in it.

Every way in reads a submission through `read_submission` (texgl grade --submission, Gradescope's
run_autograder, grade-batch, texgl render/view --hooks), by one set of layout rules:
- the hook files are taken by their exact names (framework/hookspec.py) from one folder, the top level, or,
  when the top level holds no hook file: the one folder (or the one zip) it holds, as students zip or upload
  their folder as often as its contents; then, for a known assignment, a folder named after it or the student
  repository's `assignments/ASSIGNMENT/`;
- a hook file elsewhere or under a near-miss name is named, with what to do ("found 01_mapping/x/mapping.glsl:
  move it to the top level", "Mapping.GLSL: the file must be named mapping.glsl"), and never used; nothing is
  ever taken from `assignments/` instead: a missing file fails the tests that need it, with the expected names.
The grader may run as root, and the submission is the student's: in a folder every entry is `lstat`ed, links
are never followed, only regular files are opened (O_NOFOLLOW | O_NONBLOCK: a symlink to /proc/kmsg or a FIFO
can neither redirect nor block the read), fstat'ed again, and read up to MAX_FILE bytes; a zip is read in
memory, never extracted: an entry outside the archive (absolute, `..`, a drive) or twice in it refuses the zip,
a link entry is refused, and sizes and counts are bounded whatever its headers say.
A student GLSL file is checked as the composer checks it (framework/shaders/hook_source.py): no `#line`,
`#extension` or `#version`, no `#include` but of the framework's support pieces by name (as 03's stub does), line
ends and characters read as the compiler reads them, balanced braces; any other include would reach files
outside the submission, and quote them back in the compiler's message.
"""

from __future__ import annotations

import difflib
import os
import re
import stat
import zipfile
import zlib
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

from autograder.names import shown as escaped
from framework.hookspec import HOOKS, PYTHON_HOOKS
from framework.shaders.hook_source import check, quoted, source_lines

MAX_FILE = 1 << 20  # a hook file over 1 MiB is not a hook file
MAX_NOTES = 20
MAX_ENTRIES = 5000  # entries looked at in a folder or a zip: a student's whole repository fits
MAX_DEPTH = 6  # folder levels looked into for misplaced hook files
MAX_ZIP = 64 << 20  # bytes: a zip larger than this is not a hook submission (Gradescope's upload limit is 100 MB)
# hook file name → its assignment (names are unique across assignments)
EXPECTED: dict[str, str] = {**{s.file: s.assignment for s in HOOKS.values()},
                            **{h.split("/")[1]: h.split("/")[0] for h in PYTHON_HOOKS.values()}}
_KINDS = {stat.S_IFLNK: "a symbolic link", stat.S_IFIFO: "a FIFO", stat.S_IFCHR: "a character device",
          stat.S_IFBLK: "a block device", stat.S_IFSOCK: "a socket", stat.S_IFDIR: "a folder"}
_OPEN_DIR = os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW | os.O_NONBLOCK
_OPEN_FILE = os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_NOCTTY


class SubmissionError(ValueError):
    """The path is no submission at all: missing, neither a folder nor a zip, or a zip that is unreadable or
    refused. The message names the path and why."""


def expected_files(assignment: str) -> list[str]:
    return sorted(name for name, a in EXPECTED.items() if a == assignment)


@dataclass(frozen=True)
class Submission:
    files: dict[str, str]  # the usable hook files: name → text
    problems: dict[str, str] = field(default_factory=dict)  # expected name → why it cannot be used
    notes: tuple[str, ...] = ()  # entries not used, each named with the reason; where the files were found
    origin: str = "<files>"  # the folder or zip, as messages name it
    near: dict[str, str] = field(default_factory=dict)  # expected name not found → the near miss, said
    folder: Path | None = None  # the real folder the hook files were read from (None: from a zip, or texts)

    def reason(self, name: str) -> str | None:
        """Why hook file `name` cannot be used (refused, too large, missing), or None when it can."""
        if name in self.files:
            return None
        if name in self.problems:
            return self.problems[name]
        assignment = EXPECTED.get(name, "")
        return (f"{name} is missing from the submission (expected for {assignment}: "
                f"{', '.join(expected_files(assignment))})" + (f"; {self.near[name]}" if name in self.near else ""))


def check_glsl(name: str, text: str) -> str | None:
    """What the composer would refuse in a hook file (framework/shaders/hook_source.py: line ends, characters,
    directives, balance), as "name: line N: why" with the line quoted, or None. The same check, so that grade
    refuses at reading what render refuses at composing, in the same words."""
    problem = check(text)
    if problem is None:
        return None
    return f"{name}: line {problem.line}: {problem.message}{quoted(source_lines(text), problem.line)}"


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
        refused = check_glsl(name.rsplit("/", 1)[-1], text)
        if refused:
            return None, refused
    return text, None


# --- the entries of a folder, a zip or texts, before the layout rules -------------------------------------------
Reader = Callable[[str], tuple[str | None, str | None]]  # relative path → (text, None) or (None, why not)


@dataclass(frozen=True)
class _Tree:
    kinds: dict[str, int]  # relative POSIX path → file type (stat.S_IFREG, S_IFDIR, S_IFLNK...)
    read: Reader


def _skipped(name: str) -> bool:
    """Dot entries (.git, .venv, editors' files) and macOS's resource forks are nobody's submission."""
    return name.startswith(".") or name == "__MACOSX"


def _open_dir(top: int, rel: str) -> int:
    """A folder under `top` by its relative path, opened component by component without following a link."""
    fd = os.dup(top)
    for part in (p for p in rel.split("/") if p):
        try:
            sub = os.open(part, _OPEN_DIR, dir_fd=fd)
        finally:
            os.close(fd)
        fd = sub
    return fd


def _walk_folder(top: int) -> dict[str, int]:
    """The folder's entries, breadth first (the top level whole before anything deeper), lstat'ed, bounded in
    count and depth."""
    kinds: dict[str, int] = {}
    queue = [""]
    while queue and len(kinds) < MAX_ENTRIES:
        rel = queue.pop(0)
        try:
            fd = _open_dir(top, rel)
        except OSError:
            continue
        try:
            with os.scandir(fd) as it:
                names = [e.name for _, e in zip(range(MAX_ENTRIES - len(kinds)), it)]
            for name in sorted(n for n in names if not _skipped(n)):
                try:
                    kinds[rel + name] = stat.S_IFMT(os.lstat(name, dir_fd=fd).st_mode)
                except OSError:
                    continue
                if kinds[rel + name] == stat.S_IFDIR and rel.count("/") < MAX_DEPTH:
                    queue.append(rel + name + "/")
        finally:
            os.close(fd)
    return kinds


def _read_regular(dir_fd: int, name: str, shown: str) -> tuple[str | None, str | None]:
    st = os.lstat(name, dir_fd=dir_fd)
    if not stat.S_ISREG(st.st_mode):
        return None, f"{shown} is {_KINDS.get(stat.S_IFMT(st.st_mode), 'not a regular file')}: refused, not followed"
    if st.st_size > MAX_FILE:
        return None, f"{shown} is {st.st_size} bytes, over the {MAX_FILE >> 10} KiB limit for a hook file: not loaded"
    fd = os.open(name, _OPEN_FILE, dir_fd=dir_fd)
    try:
        if not stat.S_ISREG(os.fstat(fd).st_mode):  # swapped between lstat and open
            return None, f"{shown} is not a regular file: refused"
        chunks, got = [], 0
        while got <= MAX_FILE:
            chunk = os.read(fd, MAX_FILE + 1 - got)
            if not chunk:
                break
            chunks.append(chunk)
            got += len(chunk)
    finally:
        os.close(fd)
    return _check_text(shown, b"".join(chunks))


def _folder_reader(top: int) -> Reader:
    def read(rel: str) -> tuple[str | None, str | None]:
        parent, _, name = rel.rpartition("/")
        try:
            fd = _open_dir(top, parent)
            try:
                return _read_regular(fd, name, rel)
            finally:
                os.close(fd)
        except OSError as error:
            return None, f"{rel} cannot be read ({error.strerror}): refused"
    return read


def _with_parents(kinds: dict[str, int]) -> dict[str, int]:
    """The folders a zip or a set of texts names only through their entries' paths, made explicit."""
    out = dict(kinds)
    for path in kinds:
        parts = path.split("/")
        for k in range(1, len(parts)):
            out.setdefault("/".join(parts[:k]), stat.S_IFDIR)
    return out


def _zip_tree(archive: zipfile.ZipFile, shown: str) -> _Tree:
    infos = archive.infolist()
    if len(infos) > MAX_ENTRIES:
        raise SubmissionError(f"{shown}: {len(infos)} entries (at most {MAX_ENTRIES}): not a hook submission")
    kinds: dict[str, int] = {}
    by_path: dict[str, zipfile.ZipInfo] = {}
    for info in infos:
        raw = info.filename.replace("\\", "/")
        parts = PurePosixPath(raw).parts
        if raw.startswith("/") or ".." in parts or (parts and ":" in parts[0]):
            raise SubmissionError(f"{shown}: entry {info.filename!r} points outside the archive (refused)")
        if not parts or any(_skipped(p) for p in parts):
            continue
        path = "/".join(parts)
        if path in by_path and not info.is_dir():
            raise SubmissionError(f"{shown}: two entries {path!r}: which one is the submission?")
        by_path[path] = info
        kinds[path] = (stat.S_IFLNK if stat.S_ISLNK(info.external_attr >> 16)
                       else stat.S_IFDIR if info.is_dir() else stat.S_IFREG)

    def read(rel: str) -> tuple[str | None, str | None]:
        info = by_path[rel]
        if info.file_size > MAX_FILE:
            return None, f"{rel} is {info.file_size} bytes, over the {MAX_FILE >> 10} KiB limit for a hook file: not loaded"
        try:
            with archive.open(info) as src:
                data = src.read(MAX_FILE + 1)  # the header's size may lie: read no more than allowed
        except (RuntimeError, NotImplementedError, zipfile.BadZipFile, zlib.error, EOFError, OSError) as error:
            return None, f"{rel} cannot be read from {shown} ({error}): not loaded"
        return _check_text(rel, data)

    return _Tree(_with_parents(kinds), read)


def _open_zip(fd: int, shown: str) -> zipfile.ZipFile:
    """A zip from an open file descriptor (taken over), its size bounded before anything is parsed."""
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode):
        os.close(fd)
        raise SubmissionError(f"{shown}: not a regular file (refused)")
    if st.st_size > MAX_ZIP:
        os.close(fd)
        raise SubmissionError(f"{shown}: {st.st_size} bytes, over the {MAX_ZIP >> 20} MiB limit for a submission zip")
    handle = os.fdopen(fd, "rb")
    try:
        count = _declared_entries(handle)
        if count > MAX_ENTRIES:  # said before zipfile parses the central directory into one object per entry
            raise SubmissionError(f"{shown}: {count} entries (at most {MAX_ENTRIES}): not a hook submission")
        return zipfile.ZipFile(handle)
    except (zipfile.BadZipFile, OSError, ValueError, EOFError) as error:
        handle.close()
        if isinstance(error, SubmissionError):
            raise
        raise SubmissionError(f"{shown}: not a readable zip ({error})") from None


def _declared_entries(handle) -> int:
    """The entry count the zip's end-of-central-directory record declares (APPNOTE 4.3.16: the record is the
    last 22 bytes plus a comment of at most 65535), 0 where none is found (zipfile then says what is wrong)."""
    size = handle.seek(0, os.SEEK_END)
    handle.seek(max(0, size - 22 - 0xFFFF))
    tail = handle.read()
    handle.seek(0)
    at = tail.rfind(b"PK\x05\x06")
    return int.from_bytes(tail[at + 10:at + 12], "little") if at >= 0 and len(tail) >= at + 22 else 0


def _looks_zipped(fd: int) -> bool:
    with os.fdopen(os.dup(fd), "rb") as handle:
        return zipfile.is_zipfile(handle)


# --- the layout rules ----------------------------------------------------------------------------------------
def _children(kinds: dict[str, int], folder: str) -> list[str]:
    return [p for p in kinds if p.startswith(folder) and "/" not in p[len(folder):] and p != folder]


def _holds_hooks(kinds: dict[str, int], folder: str) -> bool:
    return any(p.rsplit("/", 1)[-1] in EXPECTED for p in _children(kinds, folder))


def _root(kinds: dict[str, int], assignment: str | None) -> tuple[str, list[str]]:
    """The folder ("" or "a/b/") the hook files are taken from, and the note saying so when it is not the top."""
    root, notes = "", []
    top = _children(kinds, "")
    if not _holds_hooks(kinds, "") and len(top) == 1 and kinds[top[0]] == stat.S_IFDIR:
        root = top[0] + "/"
        notes.append(f"the hook files are taken from {root} (the one folder at the top level)")
    if assignment and not _holds_hooks(kinds, root):
        for inner in (f"{root}{assignment}/", f"{root}assignments/{assignment}/"):
            if kinds.get(inner[:-1]) == stat.S_IFDIR and _holds_hooks(kinds, inner):
                root = inner
                notes.append(f"the hook files are taken from {root} (the folder of {assignment})")
                break
    return root, notes


def _near_target(base: str, names: list[str]) -> str | None:
    """The expected name `base` is a near miss of: another case, an added extension, a typo in a code file."""
    lower = base.lower()
    for name in names:
        if lower == name.lower() or lower.startswith(name.lower() + "."):
            return name
    if base.endswith((".glsl", ".py")):
        close = difflib.get_close_matches(base, names, n=1, cutoff=0.85)
        return close[0] if close else None
    return None


def _collect(tree: _Tree, assignment: str | None, origin: str, notes: list[str],
             folder: Path | None = None) -> Submission:
    """The Submission a tree makes under the layout rules; `folder` is the tree's real folder, if it has one."""
    kinds = tree.kinds
    root, found_at = _root(kinds, assignment)
    notes = notes + found_at
    wanted = expected_files(assignment) if assignment else sorted(EXPECTED)
    files, problems, near = {}, {}, {}
    for path in sorted(_children(kinds, root)):
        name = path[len(root):]
        if name not in EXPECTED:
            continue
        if kinds[path] != stat.S_IFREG:
            problems[name] = f"{path} is {_KINDS.get(kinds[path], 'not a regular file')}: refused, not followed"
            continue
        text, problem = tree.read(path)
        if text is not None:
            files[name] = text
        else:
            problems[name] = problem
    where = "the top level" if not root else root
    at_root = set(_children(kinds, root))
    for path in sorted(p for p, kind in kinds.items() if kind != stat.S_IFDIR):
        base = re.split(r"[\\/]", path)[-1]  # a Windows zip's backslashes are separators too
        if path in at_root and path[len(root):] in EXPECTED:
            continue
        target = _near_target(base, sorted(EXPECTED) if path in at_root else wanted)
        if target is None:
            if path in at_root and base.endswith((".glsl", ".py")):
                notes.append(f"{path}: not a hook file of any assignment (ignored)")
            continue
        if target in files or target in problems:
            notes.append(f"{path}: ignored (the {target} of {where} is the one graded)")
            continue
        said = (f"{path}: the file must be named {target}" if path in at_root else
                f"found {path}: move it to {where}" + ("" if base == target else f" and name it {target}"))
        near.setdefault(target, said)
        notes.append(said)
    # names come from the submission: a name that is not UTF-8 is shown escaped, never decoded strictly
    return Submission(files, {k: escaped(v) for k, v in problems.items()}, tuple(escaped(n) for n in notes[:MAX_NOTES]),
                      escaped(origin), {k: escaped(v) for k, v in near.items()},
                      folder / root if folder is not None else None)


def read_submission(path: Path, assignment: str | None = None) -> Submission:
    """The hook files of a submission, a folder or a zip, under the layout rules (above). `assignment`, when
    known, lets its folder be found inside a larger one and keeps near misses to its own files."""
    path = Path(path)
    try:
        top = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)  # the path the user gave may be a link
    except FileNotFoundError:
        raise SubmissionError(f"{path}: not found (resolved to {path.resolve()})") from None
    except OSError as error:
        raise SubmissionError(f"{path}: cannot be opened ({error.strerror})") from None
    if not stat.S_ISDIR(os.fstat(top).st_mode):
        named_zip = path.suffix.lower() == ".zip"  # then a broken one is said to be a broken zip
        if not stat.S_ISREG(os.fstat(top).st_mode) or not (named_zip or _looks_zipped(top)):
            os.close(top)
            if path.name in EXPECTED:
                raise SubmissionError(f"{path}: a hook file; a submission is the folder that holds it "
                                      f"({path.parent}), or a zip of that folder")
            raise SubmissionError(f"{path}: neither a folder nor a zip (a submission is the folder of the hook "
                                  "files, or a zip of it)")
        with _open_zip(top, path.name) as archive:
            return _collect(_zip_tree(archive, path.name), assignment, str(path), [])
    try:
        kinds = _walk_folder(top)
        top_level = _children(kinds, "")
        if (not _holds_hooks(kinds, "") and len(top_level) == 1 and kinds[top_level[0]] == stat.S_IFREG
                and top_level[0].lower().endswith(".zip")):  # a folder holding only its zip: Gradescope, a batch
            fd = os.open(top_level[0], _OPEN_FILE, dir_fd=top)
            with _open_zip(fd, top_level[0]) as archive:
                return _collect(_zip_tree(archive, top_level[0]), assignment, str(path),
                                [f"the hook files are taken from {top_level[0]} (the one zip at the top level)"])
        return _collect(_Tree(kinds, _folder_reader(top)), assignment, str(path), [], path)
    finally:
        os.close(top)


def from_files(files: dict[str, str], origin: str = "<files>") -> Submission:
    """A submission given as texts (the grader's tests, references): the same names and contents checks."""
    kinds = _with_parents({name: stat.S_IFREG for name in files})
    return _collect(_Tree(kinds, lambda rel: _check_text(rel, files[rel].encode("utf-8", errors="replace"))),
                    None, origin, [])
