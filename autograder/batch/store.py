"""Where a batch keeps its work: OUT/students/NAME/ holds one student's record.json (the row of the class
report, with the digest it was graded for), results.json, report.html and the diff images. A student's folder
is built beside the final one and renamed into place whole, so a batch killed at any instant (SIGKILL, a
reboot) leaves every student either done or not started; a rerun grades only what is missing or whose digest
changed (the submission's hook files, or the grader's tests and references for the assignment)."""

from __future__ import annotations

import functools
import hashlib
import json
import os
import shutil
from pathlib import Path

from autograder.assignments import get
from autograder.report import write_atomic
from autograder.submission import read_submission
from framework import strict_json

from autograder.batch.discover import Entry
from autograder.status import GRADER_ERROR

RECORD = "record.json"
FORMAT = 3  # of record.json: a record of another format is graded again (its fields may be missing or mean else)
_TMP = ".tmp."


@functools.cache
def grader_digest(assignment: str) -> str:
    """What the grading of `assignment` depends on besides the submission: its tests and reference manifest."""
    folder = get(assignment)
    h = hashlib.sha256()
    for path in sorted(folder.tests.glob("*.py")) + [folder.references / "manifest.json"]:
        if path.is_file():
            h.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def digest(entry: Entry, assignment: str, hidden: bool) -> str:
    """The content digest that decides whether `entry` needs grading: the hook files as the grader reads
    them (other files in the folder do not count), or the source's bytes when it could not be read."""
    if entry.folder is not None:
        sub = read_submission(entry.folder, assignment)
        content = {"files": sub.files, "problems": sub.problems}
    else:
        data = entry.source.read_bytes() if entry.source.is_file() and not entry.source.is_symlink() else b""
        content = {"error": entry.error, "source": hashlib.sha256(data).hexdigest()}
    text = json.dumps({"format": FORMAT, "assignment": assignment, "hidden": hidden, "grader": grader_digest(assignment), **content},
                      sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


class Store:
    def __init__(self, out: Path) -> None:
        self.students = out / "students"
        self.students.mkdir(parents=True, exist_ok=True)

    def clean(self) -> None:
        """Remove the half-built folders a killed batch left behind."""
        for path in self.students.glob(_TMP + "*"):
            shutil.rmtree(path, ignore_errors=True)

    def record(self, name: str) -> dict | None:
        try:
            return json.loads((self.students / name / RECORD).read_text())
        except (OSError, ValueError):
            return None

    def done(self, name: str, digest_: str) -> bool:
        """Graded for this digest; a grader error is not final (the grader's own failure: tried again)."""
        record = self.record(name)
        return record is not None and record.get("digest") == digest_ and record.get("status") != GRADER_ERROR

    def scratch(self, name: str) -> Path:
        """An empty folder to build `name`'s results in (then `commit`)."""
        path = self.students / f"{_TMP}{name}.{os.getpid()}"
        shutil.rmtree(path, ignore_errors=True)
        path.mkdir()
        return path

    def commit(self, name: str, scratch: Path, record: dict) -> None:
        """Write the record last, then put the folder in place whole (the old one, if any, out of the way first)."""
        write_atomic(scratch / RECORD, (strict_json.dumps(record, indent=1, sort_keys=True) + "\n").encode())
        final = self.students / name
        old = self.students / f"{_TMP}old.{name}.{os.getpid()}"
        if final.exists():
            os.replace(final, old)
        os.replace(scratch, final)
        shutil.rmtree(old, ignore_errors=True)
