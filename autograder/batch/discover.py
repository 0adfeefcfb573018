"""What the submissions are: one per folder or zip in SUBMISSIONS, or Gradescope's export layout
(`submission_metadata.yml` beside a folder per submission). Each is read by autograder.submission's
`read_submission`, as `texgl grade --submission` and Gradescope read one (one wrapping folder, zips read in
memory and checked, near misses named): a submission that cannot be read at all (a hostile or broken zip, a
symbolic link) becomes an entry with an `error` and its status (not a submission, name collision), a row
without a grading."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from autograder.names import normalised, shown
from autograder.status import NAME_COLLISION, NOT_A_SUBMISSION
from autograder.submission import SubmissionError, read_submission


@dataclass(frozen=True)
class Entry:
    name: str  # the key of its record and row: the export's submission id, or the folder's (zip's) own name
    source: Path  # the folder or zip it came from
    folder: Path | None  # the submission to grade, a folder or a zip (`source`); None when `error`
    error: str = ""  # why it cannot be graded
    status: str = NOT_A_SUBMISSION  # its status when it cannot be graded
    display: str = ""  # the name shown beside the key: the submitters' names in an export, else the key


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


def discover(root: Path, assignment: str | None = None) -> list[Entry]:
    """The submissions under `root`, in key order, each checked readable (for `assignment`, when given)."""
    names = _gradescope_names(root) if (root / "submission_metadata.yml").is_file() else {}
    entries: list[Entry] = []
    for path in sorted(root.iterdir()):
        if path.name.startswith(".") or path.name == "submission_metadata.yml":
            continue
        is_zip = path.suffix.lower() == ".zip" and not path.is_dir()
        if not (path.is_dir() or is_zip or path.is_symlink()):
            continue  # a loose file beside the submissions (a CSV, a README) is not one
        name = shown(path.name[:-4] if is_zip else path.name)
        display = shown(names.get(path.name, name))
        if path.is_symlink():
            entries.append(Entry(name, path, None, f"{shown(path.name)} is a symbolic link (refused)", display=display))
            continue
        try:
            read_submission(path, assignment)
            entries.append(Entry(name, path, path, display=display))
        except SubmissionError as error:
            entries.append(Entry(name, path, None, shown(str(error).replace(f"{path}: ", f"{path.name}: ", 1)),
                                 display=display))
    return sorted(_collisions(entries), key=lambda e: e.name)
