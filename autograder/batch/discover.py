"""What the submissions are: one per folder or zip in SUBMISSIONS, or Gradescope's export layout
(`submission_metadata.yml` beside a folder per submission). Everything here is untrusted: a zip's entries are
checked (no absolute paths, no `..`, no links, sizes and counts bounded) and only the expected hook files are
taken out of it, by name, into a folder the grader owns; folders are read by autograder.submission's strict
reader. A submission that cannot be read becomes an entry with an `error` and its status (not a submission,
name collision), a row without a grading."""

from __future__ import annotations

import stat
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from autograder.names import normalised, shown
from autograder.status import NAME_COLLISION, NOT_A_SUBMISSION
from autograder.submission import EXPECTED, MAX_FILE

MAX_ENTRIES = 500  # a zip of more entries than this is not a student's hook folder
MAX_TOTAL = 16 << 20  # bytes, uncompressed, summed over the entries we take


@dataclass(frozen=True)
class Entry:
    name: str  # the key of its record and row: the export's submission id, or the folder's (zip's) own name
    source: Path  # the folder or zip it came from
    folder: Path | None  # the hook folder to grade (None when `error`)
    error: str = ""  # why it cannot be graded
    status: str = NOT_A_SUBMISSION  # its status when it cannot be graded
    display: str = ""  # the name shown beside the key: the submitters' names in an export, else the key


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


def _collisions(entries: list[Entry]) -> list[Entry]:
    """Two submissions with one key (alice/ and alice.zip), or whose shown names are one after normalising
    ("Alice  Martin", "Alice_Martin"): neither row is graded, each names the other, none takes the other's row."""
    by_name: dict[str, list[Entry]] = {}
    for e in entries:
        by_name.setdefault(normalised(e.display), []).append(e)
    out = []
    for group in by_name.values():
        if len(group) == 1:
            out += group
            continue
        who = ", ".join(f"{e.display!r} ({shown(e.source.name)})" for e in group)
        keys = [e.name for e in group]
        for e in group:  # a shared key becomes the source's own name, so each keeps a row of its own
            name = shown(e.source.name) if keys.count(e.name) > 1 else e.name
            out.append(Entry(name, e.source, None, f"name collision: {who} are one name after normalising "
                             "spaces, case and punctuation: rename one and grade again", NAME_COLLISION, e.display))
    return out


def discover(root: Path, unpacked: Path) -> list[Entry]:
    """The submissions under `root`, in key order; zips are unpacked under `unpacked`."""
    names = _gradescope_names(root) if (root / "submission_metadata.yml").is_file() else {}
    entries: list[Entry] = []
    for path in sorted(root.iterdir()):
        if path.name.startswith(".") or path.name == "submission_metadata.yml":
            continue
        is_zip = path.suffix.lower() == ".zip" and not path.is_dir()
        name = shown(path.name[:-4] if is_zip else path.name)
        display = shown(names.get(path.name, name))
        if path.is_symlink():
            entries.append(Entry(name, path, None, f"{shown(path.name)} is a symbolic link (refused)", display=display))
        elif path.is_dir():
            entries.append(Entry(name, path, _hook_folder(path), display=display))
        elif is_zip:
            try:
                entries.append(Entry(name, path, unpack_zip(path, unpacked / name), display=display))
            except ValueError as error:
                entries.append(Entry(name, path, None, shown(str(error)), display=display))
    return sorted(_collisions(entries), key=lambda e: e.name)
