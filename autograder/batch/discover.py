"""What the submissions are: one per folder or zip in SUBMISSIONS, or Gradescope's export layout
(`submission_metadata.yml` beside a folder per submission). Each is read by autograder.submission's
`read_submission`, as `texgl grade --submission` and Gradescope read one (one wrapping folder, zips read in
memory and checked, near misses named): a submission that cannot be read at all (a hostile or broken zip, a
symbolic link) becomes an entry with an `error`, graded as an error row."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from autograder.submission import SubmissionError, read_submission

_SAFE = re.compile(r"[^A-Za-z0-9._@-]+")


@dataclass(frozen=True)
class Entry:
    name: str  # the student, safe as a file name: the key of every record and row
    source: Path  # the folder or zip in SUBMISSIONS
    folder: Path | None  # the submission to grade, a folder or a zip (`source`); None when `error`
    error: str = ""  # why it cannot be graded


def safe_name(text: str) -> str:
    name = _SAFE.sub("_", text).strip("._-@") or "unnamed"  # no hidden file, option or formula
    return name[:100]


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


def discover(root: Path, assignment: str | None = None) -> list[Entry]:
    """The submissions under `root`, in name order, each checked readable (for `assignment`, when given)."""
    names = _gradescope_names(root) if (root / "submission_metadata.yml").is_file() else {}
    entries: dict[str, Entry] = {}
    for path in sorted(root.iterdir()):
        if path.name.startswith(".") or path.name == "submission_metadata.yml":
            continue
        is_zip = path.suffix.lower() == ".zip"
        if not (path.is_dir() or is_zip or path.is_symlink()):
            continue  # a loose file beside the submissions (a CSV, a README) is not one
        name = safe_name(names.get(path.name, path.name[:-4] if is_zip else path.name))
        while name in entries:  # two students of the same name keep both rows
            name += "_"
        if path.is_symlink():
            entries[name] = Entry(name, path, None, f"{path.name} is a symbolic link (refused)")
            continue
        try:
            read_submission(path, assignment)
            entries[name] = Entry(name, path, path)
        except SubmissionError as error:
            entries[name] = Entry(name, path, None, str(error).replace(f"{path}: ", f"{path.name}: ", 1))
    return sorted(entries.values(), key=lambda e: e.name)
