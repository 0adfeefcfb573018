"""Gradescope: the results.json run_autograder leaves when `texgl grade` did not grade: it crashed, the venv is
broken (a dependency missing), the submission is not one (exit code 2: a missing hook file, say). Gradescope
shows nothing without a results.json, so this one says why, with score 0.

    python3 fallback_results.py RESULTS EXIT_CODE LOG

keeps RESULTS when the grade ran (exit code 0 or 1) and wrote a results.json (an object with a score and
tests); else writes one whose output is the reason and the end of LOG (`texgl grade`'s output). Standard
library only: it must run where the venv does not.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

LOG_TAIL = 20_000  # characters: the end of the log, where the error is


def graded(results: Path, code: int) -> bool:
    if code > 1 or not results.is_file():
        return False
    try:
        data = json.loads(results.read_text())
    except (OSError, ValueError):
        return False
    return isinstance(data, dict) and isinstance(data.get("score"), (int, float)) and isinstance(data.get("tests"), list)


def failure(code: int, log: str) -> dict:
    if code == 2:  # texgl's exit code for bad input: here, the submission
        reason = "Your submission could not be graded (texgl grade exited with 2: bad input):"
    else:
        reason = (f"Grading could not run (texgl grade exited with {code}, without results): this is not your "
                  "score; please tell your instructor. The grader's output:")
    status = "not a submission" if code == 2 else "grader error"  # autograder/status.py's words (no import here)
    return {"score": 0, "tests": [], "output": f"{reason} (status: {status})\n\n{log[-LOG_TAIL:].strip()}\n",
            "output_format": "text", "visibility": "visible", "extra_data": {"status": status}}


def main(argv: list[str]) -> int:
    results, code, log = Path(argv[1]), int(argv[2]), Path(argv[3])
    if not graded(results, code):
        text = log.read_text(errors="replace") if log.is_file() else ""
        results.parent.mkdir(parents=True, exist_ok=True)
        results.write_text(json.dumps(failure(code, text), indent=2, allow_nan=False) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
