"""What the submissions are: one per folder or zip in SUBMISSIONS, or Gradescope's export layout
(`submission_metadata.yml` beside a folder per submission). Everything here is untrusted: a zip's entries are
checked (no absolute paths, no `..`, no links, sizes and counts bounded) and only the expected hook files are
taken out of it, by name, into a folder the grader owns; folders are read by autograder.submission's strict
reader. A submission that cannot be read becomes an entry with an `error`, graded as an error row."""

from __future__ import annotations

import re
import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from autograder.submission import EXPECTED, MAX_FILE

MAX_ENTRIES = 500  # a zip of more entries than this is not a student's hook folder
MAX_TOTAL = 16 << 20  # bytes, uncompressed, summed over the entries we take
_SAFE = re.compile(r"[^A-Za-z0-9._@-]+")


@dataclass(frozen=True)
class Entry:
    name: str  # the student, safe as a file name: the key of every record and row
    source: Path  # the folder or zip it came from
    folder: Path | None  # the hook folder to grade (None when `error`)
    error: str = ""  # why it cannot be graded


def safe_name(text: str) -> str:
    name = _SAFE.sub("_", text).strip("._-@") or "unnamed"  # no hidden file, option or formula
    return name[:100]


def _hook_folder(folder: Path) -> Path:
    """Students zip their folder as often as its contents: descend into one lone wrapping folder."""
    children = [p for p in folder.iterdir() if not p.name.startswith((".", "__MACOSX"))]
    if len(children) == 1 and children[0].is_dir() and not children[0].is_symlink():
        return children[0]
    return folder


def unpack_zip(path: Path, into: Path) -> Path:
    """The expected hook files of zip `path`, written into `into` (created afresh); ValueError says why not."""
    try:
        archive = zipfile.ZipFile(path)
    except (zipfile.BadZipFile, OSError) as error:
        raise ValueError(f"{path.name}: not a readable zip ({error})") from None
    with archive:
        infos = archive.infolist()
        if len(infos) > MAX_ENTRIES:
            raise ValueError(f"{path.name}: {len(infos)} entries (at most {MAX_ENTRIES})")
        taken: dict[str, zipfile.ZipInfo] = {}
        for info in infos:
            parts = PurePosixPath(info.filename.replace("\\", "/")).parts
            if info.filename.startswith(("/", "\\")) or ".." in parts or (parts and ":" in parts[0]):
                raise ValueError(f"{path.name}: entry {info.filename!r} points outside the archive (refused)")
            if stat.S_ISLNK(info.external_attr >> 16):
                raise ValueError(f"{path.name}: entry {info.filename!r} is a symbolic link (refused)")
            if info.is_dir() or not parts or parts[-1] not in EXPECTED or "__MACOSX" in parts:
                continue
            if parts[-1] in taken:
                raise ValueError(f"{path.name}: two {parts[-1]} ({taken[parts[-1]].filename}, {info.filename}): "
                                 "which one is the submission?")
            if info.file_size > MAX_FILE:
                raise ValueError(f"{path.name}: {info.filename} is {info.file_size} bytes (at most {MAX_FILE})")
            taken[parts[-1]] = info
        if sum(i.file_size for i in taken.values()) > MAX_TOTAL:
            raise ValueError(f"{path.name}: the hook files exceed {MAX_TOTAL} bytes")
        into.mkdir(parents=True, exist_ok=True)
        for old in into.iterdir():
            old.unlink()
        for name, info in taken.items():
            with archive.open(info) as src:
                data = src.read(MAX_FILE + 1)  # the header's size may lie: read no more than allowed
            if len(data) > MAX_FILE:
                raise ValueError(f"{path.name}: {info.filename} unpacks to more than {MAX_FILE} bytes")
            (into / name).write_bytes(data)
    return into


def _gradescope_names(root: Path) -> dict[str, str]:
    """Gradescope's export: folder name → the submitters' names (or e-mails), from submission_metadata.yml."""
    import yaml

    try:
        meta = yaml.safe_load((root / "submission_metadata.yml").read_text(encoding="utf-8", errors="replace"))
    except yaml.YAMLError as error:
        raise ValueError(f"{root / 'submission_metadata.yml'}: not YAML ({error})") from None
    names = {}
    for folder, info in (meta or {}).items() if isinstance(meta, dict) else ():
        people = info.get(":submitters", []) if isinstance(info, dict) else []
        who = [str(p.get(":name") or p.get(":email") or "") for p in people if isinstance(p, dict)]
        if any(who):
            names[str(folder)] = "+".join(w for w in who if w)
    return names


def discover(root: Path, unpacked: Path) -> list[Entry]:
    """The submissions under `root`, in name order; zips are unpacked under `unpacked`."""
    names = _gradescope_names(root) if (root / "submission_metadata.yml").is_file() else {}
    entries: dict[str, Entry] = {}
    for path in sorted(root.iterdir()):
        if path.name.startswith(".") or path.name == "submission_metadata.yml":
            continue
        base = path.name[:-4] if path.suffix.lower() == ".zip" else path.name
        name = safe_name(names.get(path.name, base))
        while name in entries:  # two students of the same name keep both rows
            name += "_"
        if path.is_symlink():
            entries[name] = Entry(name, path, None, f"{path.name} is a symbolic link (refused)")
        elif path.is_dir():
            entries[name] = Entry(name, path, _hook_folder(path))
        elif path.suffix.lower() == ".zip":
            try:
                entries[name] = Entry(name, path, unpack_zip(path, unpacked / name))
            except ValueError as error:
                entries[name] = Entry(name, path, None, str(error))
    return sorted(entries.values(), key=lambda e: e.name)
