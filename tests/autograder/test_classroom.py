"""GitHub Classroom: the workflow `texgl classroom` writes, valid YAML against a hand-written JSON schema of the
workflow keys it uses (GitHub's published schema, schemastore's github-workflow.json, cannot be fetched here: no
network) and following Classroom's autograding convention (checks: write, a grading step whose `result` output
the reporter action reads from <ID>_RESULTS); its steps' commands run here as a runner would (the install step
is `make setup`, the project's own, which the suite's machine has already run: the test checks the target
exists), and the reporter's reading of the result emulated: the points it would send are the grading's."""

from __future__ import annotations

import base64
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

from autograder import classroom
from autograder.grade import GradeResult
from autograder.plugin import Outcome
from framework import strict_json
from framework.hooks import ROOT, SOLUTIONS

ASSIGNMENT = "01_mapping"
_STEP = {"type": "object", "additionalProperties": False, "properties": {
    "name": {"type": "string"}, "id": {"type": "string", "pattern": r"^[A-Za-z0-9]+$"},
    "uses": {"type": "string", "pattern": r"^[\w.-]+/[\w.-]+@v\d+$"},
    "run": {"type": "string"}, "if": {"type": "string"}, "with": {"type": "object"},
    "env": {"type": "object", "additionalProperties": {"type": "string"}}},
    "oneOf": [{"required": ["uses"]}, {"required": ["run"]}]}
SCHEMA = {"type": "object", "required": ["name", "on", "jobs", "permissions"], "additionalProperties": False,
          "properties": {
    "name": {"const": "Autograding Tests"},
    "permissions": {"type": "object", "required": ["checks"], "properties": {"checks": {"const": "write"}},
                    "additionalProperties": {"enum": ["read", "write", "none"]}},
    "on": {"type": "array", "minItems": 1, "items": {"enum": ["push", "workflow_dispatch", "repository_dispatch"]}},
    "jobs": {"type": "object", "minProperties": 1, "additionalProperties": {
        "type": "object", "required": ["runs-on", "steps"], "additionalProperties": False, "properties": {
            "runs-on": {"type": "string"}, "if": {"type": "string"},
            "timeout-minutes": {"type": "integer", "minimum": 1},
            "steps": {"type": "array", "minItems": 1, "items": _STEP}}}}}}
_OUTPUT = re.compile(r"^\$\{\{ steps\.([A-Za-z0-9]+)\.outputs\.([a-z]+) \}\}$")


def _load(path: Path) -> dict:
    # YAML 1.1 reads the key `on` as True; GitHub reads it as the string "on"
    flow = yaml.safe_load(path.read_text())
    return {("on" if k is True else k): v for k, v in flow.items()}


@pytest.fixture(scope="module")
def workflow(tmp_path_factory) -> tuple[Path, dict]:
    from framework.cli import main

    path = tmp_path_factory.mktemp("template") / ".github" / "workflows" / "classroom.yml"
    assert main(["classroom", ASSIGNMENT, "-o", str(path)]) == 0
    return path, _load(path)


def test_the_workflow_follows_classrooms_convention(workflow):
    path, flow = workflow
    jsonschema.validate(flow, SCHEMA)
    with pytest.raises(jsonschema.ValidationError):  # the schema can fail: a step with neither uses nor run
        jsonschema.validate({**flow, "jobs": {"grade": {"runs-on": "x", "steps": [{"name": "nothing"}]}}}, SCHEMA)
    [job] = flow["jobs"].values()
    ids = {s["id"] for s in job["steps"] if "id" in s}
    [reporter] = [s for s in job["steps"] if s.get("uses", "").startswith(classroom.REPORTER.split("@")[0])]
    runners = [r.strip() for r in reporter["with"]["runners"].split(",")]
    for runner in runners:  # each runner's result reaches the reporter under the name it reads
        step, output = _OUTPUT.match(reporter["env"][f"{runner.upper()}_RESULTS"]).groups()
        assert step == runner and step in ids and output == "result"
    assert f"grade {ASSIGNMENT} " in next(s["run"] for s in job["steps"] if s.get("id") == runners[0])
    assert path.read_text().startswith(f"# GitHub Classroom autograding for {ASSIGNMENT}")


def test_it_is_written_once_unless_forced_and_for_a_known_assignment(workflow, capsys):
    from framework.cli import main

    path, _ = workflow
    before = path.read_text()
    path.write_text(before + "# the instructor's own line\n")
    assert main(["classroom", ASSIGNMENT, "-o", str(path)]) == 2 and "--force" in capsys.readouterr().err
    assert path.read_text().endswith("# the instructor's own line\n")
    assert main(["classroom", ASSIGNMENT, "-o", str(path), "--force"]) == 0 and path.read_text() == before
    assert main(["classroom", "01_maping", "-o", str(path.with_name("x.yml"))]) == 2
    assert 'did you mean "01_mapping"' in capsys.readouterr().err and not path.with_name("x.yml").exists()


def _reporter(env: dict[str, str], runners: str) -> tuple[float, float, bool]:
    """What classroom-resources/autograding-grading-reporter@v1 does with them (src/main.js,
    src/notify-classroom.js): each runner's <ID>_RESULTS decoded; the tests' scores and the runners' max_score
    summed into "Points X/Y"; the job failed when a runner's status is fail or error."""
    results = [json.loads(base64.b64decode(env[f"{r.strip().upper()}_RESULTS"])) for r in runners.split(",")]
    total = sum(t["score"] for r in results if r["max_score"] for t in r["tests"])
    return total, sum(r["max_score"] for r in results), any(r["status"] in ("fail", "error") for r in results)


@pytest.mark.gl
def test_the_steps_run_here_and_the_reporter_gets_the_grading_points(workflow, tmp_path):
    _, flow = workflow
    [job] = flow["jobs"].values()
    checkout = tmp_path / "checkout"  # a student's push: a solution in the assignment's folder
    (checkout / "assignments" / ASSIGNMENT).mkdir(parents=True)
    shutil.copy(SOLUTIONS / ASSIGNMENT / "mapping.glsl", checkout / "assignments" / ASSIGNMENT)
    output, outputs = tmp_path / "github_output", {}
    env = {**os.environ, "GITHUB_OUTPUT": str(output), "GITHUB_PATH": str(tmp_path / "github_path"),
           "PYTHONPATH": str(ROOT), "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for step in job["steps"]:
        if "run" in step and step["run"].startswith("make setup"):
            assert "\nsetup:" in (ROOT / "Makefile").read_text()  # done on this machine already
        elif "run" in step:  # as GitHub runs a step: bash -e -o pipefail, in the checkout
            done = subprocess.run(["bash", "--noprofile", "--norc", "-eo", "pipefail", "-c", step["run"]],
                                  cwd=checkout, env=env, capture_output=True, text=True, timeout=240)
            assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
            outputs[step["id"]] = dict(line.split("=", 1) for line in output.read_text().splitlines())
        elif step["uses"].startswith(classroom.REPORTER.split("@")[0]):
            given = {k: outputs[m[1]][m[2]] for k, v in step["env"].items() if (m := _OUTPUT.match(v))}
            points, max_points, failed = _reporter(given, step["with"]["runners"])
    graded = strict_json.loads((checkout / "results.json").read_text())  # Gradescope's, from the same grading
    assert points == max_points == sum(t["max_score"] for t in graded["tests"]) == graded["score"] > 0
    assert not failed and (checkout / "report.html").is_file()


def _graded(*statuses: str) -> GradeResult:
    outcomes = [Outcome(f"test_public.py::test_{k}", f"test_{k}", ASSIGNMENT, 2.0, "visible", False, True, status,
                        {"passed": 2.0, "failed": 0.5}.get(status, 0.0), f"{status} because") for k, status in
                enumerate(statuses)]
    return GradeResult(ASSIGNMENT, "assignments/01_mapping", outcomes, 1.0)


def test_failing_tests_lose_points_not_the_check_mark_and_nothing_graded_fails_the_job():
    stub = classroom.runner_result(_graded("not_implemented", "not_implemented"))
    mixed = classroom.runner_result(_graded("passed", "failed", "error"))
    none = classroom.runner_result(_graded())
    assert _reporter({"TEXGL_RESULTS": classroom.encode(stub)}, "texgl") == (0.0, 4.0, False)
    assert _reporter({"TEXGL_RESULTS": classroom.encode(mixed)}, "texgl") == (2.5, 6.0, False)  # partial credit
    assert [t["status"] for t in mixed["tests"]] == ["pass", "fail", "error"]
    assert mixed["tests"][1]["message"] == "failed because"
    assert none["status"] == "error" and _reporter({"TEXGL_RESULTS": classroom.encode(none)}, "texgl")[2]
