"""GitHub Classroom: the workflow that grades a student's push and reports its points to Classroom's dashboard
(`texgl classroom ASSIGNMENT -o .github/workflows/classroom.yml`), and the runner result that carries them
(`texgl grade ... --classroom-output "$GITHUB_OUTPUT"`).

Classroom's own convention (the workflow its assignment page writes, and its reporter action,
classroom-resources/autograding-grading-reporter@v1): each grading step (a "runner", by its step id) sets the
output `result`, base64 of the JSON {"version": 1, "status": "pass" | "fail" | "error", "max_score": N,
"tests": [{"name", "status", "score", "message", ...}]} that its command and io graders write; the reporter
reads each runner listed in its `runners` input from the environment variable <RUNNER ID IN CAPITALS>_RESULTS,
adds the tests' `score`s and the runners' `max_score`s into a "Points X/Y" notice, which Classroom reads, and
fails the job when a runner's status is "fail" or "error". The job needs `checks: write`.
texgl's runner is one step, `texgl`, with one test per texgl test and its own points (partial credit included,
as `score`), so the dashboard gets the same total as `texgl grade`. Its status is "pass" whenever the grading
ran: failing tests lose their points, not the check mark (a student's first push, the stubs, showed a red cross
for a grading that went right); "error" when nothing could be graded, which does fail the job.
"""

from __future__ import annotations

import base64
import json
from pathlib import Path

import yaml

from autograder.grade import GradeResult

WORKFLOW_NAME = "Autograding Tests"  # the name Classroom gives its autograding workflow
RUNNER = "texgl"  # the grading step's id: letters and digits, as the reporter's `runners` input wants them
REPORTER = "classroom-resources/autograding-grading-reporter@v1"
MAX_MESSAGE = 2000  # characters of a failing test's message in the result (a step's outputs hold 1 MB in all)
CLASSROOM_STATUS = {"passed": "pass", "failed": "fail", "not_implemented": "fail", "error": "error"}


def runner_result(result: GradeResult) -> dict:
    """The grading as Classroom's runners report it (module docstring)."""
    tests = [{"name": o.name + (" (hidden)" if o.hidden else ""), "status": CLASSROOM_STATUS[o.status],
              "score": round(o.score, 4), "max_score": o.points, "message": o.message[:MAX_MESSAGE],
              "test_code": f"texgl grade {result.assignment}: {o.nodeid}", "filename": "", "line_no": 0,
              "duration": round(o.seconds * 1000)} for o in result.outcomes]
    return {"version": 1, "status": "pass" if result.outcomes else "error", "max_score": result.max_score,
            "tests": tests}


def encode(result: dict) -> str:
    return base64.b64encode(json.dumps(result, separators=(",", ":")).encode()).decode()


def append_output(result: GradeResult, path: Path) -> None:
    """`result=<base64>` appended to `path`: GitHub's step-output file ($GITHUB_OUTPUT) takes one line per output."""
    with open(path, "a", encoding="utf-8") as out:
        out.write(f"result={encode(runner_result(result))}\n")


def workflow(assignment: str) -> dict:
    """The workflow for `assignment`, as GitHub reads it: it grades the student's hook folder of the checkout
    (the template repository is the one `texgl package-student` writes) with the public tests, headless."""
    grade = (f"texgl grade {assignment} --submission assignments/{assignment} "
             '--classroom-output "$GITHUB_OUTPUT" --results results.json --report report.html '
             "|| [ $? -eq 1 ]")  # 1: graded, some test failed (the points say it); 2: nothing graded
    return {
        "name": WORKFLOW_NAME,
        "on": ["push", "workflow_dispatch", "repository_dispatch"],
        "permissions": {"checks": "write", "actions": "read", "contents": "read"},
        "jobs": {"run-autograding-tests": {
            "runs-on": "ubuntu-22.04",
            "if": "github.actor != 'github-classroom[bot]'",  # not the template's own first commit
            "timeout-minutes": 20,
            "steps": [
                {"name": "Checkout code", "uses": "actions/checkout@v4"},
                {"name": "Install texgl (Debian packages and .venv, as make test does)",
                 "run": 'make setup && echo "$PWD/.venv/bin" >> "$GITHUB_PATH"'},
                {"name": f"Grade {assignment}", "id": RUNNER, "run": grade},
                {"name": "Autograding Reporter", "uses": REPORTER,
                 "env": {f"{RUNNER.upper()}_RESULTS": f"${{{{ steps.{RUNNER}.outputs.result }}}}"},
                 "with": {"runners": RUNNER}},
                {"name": "Keep the report", "if": "always()", "uses": "actions/upload-artifact@v4",
                 "with": {"name": "texgl-report", "path": "results.json\nreport.html\n",
                          "if-no-files-found": "ignore"}},
            ]}},
    }


class _Dumper(yaml.SafeDumper):
    """Multi-line strings as YAML literal blocks, as a person writes them."""


_Dumper.add_representer(str, lambda dumper, text: dumper.represent_scalar(
    "tag:yaml.org,2002:str", text, style="|" if "\n" in text else None))


def workflow_text(assignment: str) -> str:
    head = (f"# GitHub Classroom autograding for {assignment}, written by `texgl classroom {assignment}`: in the\n"
            "# template repository, .github/workflows/classroom.yml. Each push is graded with the public tests; the\n"
            "# points reach Classroom's dashboard through its reporter action.\n")
    return head + yaml.dump(workflow(assignment), Dumper=_Dumper, sort_keys=False, width=200)
