"""A submission's status: one phrase that says what happened to it, the same in class.csv, class.json,
class.html, the per-student report and Gradescope's results.json. Only "graded" means the score is the tests'
verdict on working code; every other status says why the score is what it is (0, or the tests that ran)."""

from __future__ import annotations

from dataclasses import dataclass

GRADED = "graded"
DOES_NOT_COMPILE = "does not compile"  # a hook file the compiler (GLSL) or Python refused: its tests score 0
EMPTY = "empty"  # a folder with nothing in it
NOT_A_SUBMISSION = "not a submission"  # no expected hook file (another assignment's, a PDF), or an unreadable zip
TIMED_OUT = "timed out"  # a hook ran past a deadline: the tests it was in score 0, never full marks
GRADER_ERROR = "grader error"  # the grader failed (or did not finish): graded again on the next run
NAME_COLLISION = "name collision"  # two submissions whose names are one after normalising: neither is graded
STATUSES = (GRADED, DOES_NOT_COMPILE, EMPTY, NOT_A_SUBMISSION, TIMED_OUT, GRADER_ERROR, NAME_COLLISION)
_BROKEN_WORDS = ("does not compile", "does not load")  # autograder.plugin.BROKEN's phrases


@dataclass(frozen=True)
class Status:
    status: str
    reason: str = ""  # one line: why, for every status but "graded"


def of_grading(expected: list[str], present: list[str], entries: int, collected: int, finished: int,
               pytest_exit: int, timed_out: list[str], broken: dict[str, str]) -> Status:
    """The status of one grading: `expected` hook files of the assignment, `present` those the submission
    holds (usable or refused), `entries` in its folder, the tests `collected` and `finished`, pytest's exit
    code, the messages of tests that `timed_out`, and the files found `broken` (title → message)."""
    if not present:
        if entries == 0:
            return Status(EMPTY, "the submission is empty")
        return Status(NOT_A_SUBMISSION, f"none of the expected files ({', '.join(expected)})")
    if pytest_exit not in (0, 1) or finished < collected:
        return Status(GRADER_ERROR, f"{collected - finished} of {collected} tests have no result (pytest exit {pytest_exit})")
    if timed_out:
        return Status(TIMED_OUT, timed_out[0].splitlines()[0][:300] if timed_out[0] else "a deadline passed")
    titles = [t for t in broken if t.endswith(_BROKEN_WORDS)]
    if titles:
        return Status(DOES_NOT_COMPILE, "; ".join(titles))
    return Status(GRADED)
