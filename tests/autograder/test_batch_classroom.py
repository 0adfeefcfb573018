"""The GitHub Classroom workflow file: valid against a hand-written JSON schema of the workflow keys it uses
(GitHub's published schema, schemastore's github-workflow.json, cannot be fetched here: no network), and its
grading step's command run as the runner would (the install step is `make setup`, the project's own, which the
suite's machine has already run: the test checks the target exists instead of reinstalling)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

from framework import strict_json
from framework.hooks import ROOT

pytestmark = pytest.mark.gl
WORKFLOW = ROOT / "autograder" / "classroom" / "texgl-classroom.yml"
_STEP = {"type": "object", "additionalProperties": False, "properties": {
    "name": {"type": "string"}, "uses": {"type": "string", "pattern": r"^[\w.-]+/[\w.-]+@v\d+$"},
    "run": {"type": "string"}, "if": {"type": "string"}, "with": {"type": "object"},
    "env": {"type": "object", "additionalProperties": {"type": "string"}}},
    "oneOf": [{"required": ["uses"]}, {"required": ["run"]}]}
SCHEMA = {"type": "object", "required": ["name", "on", "jobs"], "additionalProperties": False, "properties": {
    "name": {"type": "string"}, "permissions": {"type": "object"},
    "on": {"type": "object", "minProperties": 1, "propertyNames": {"enum": ["push", "pull_request", "workflow_dispatch"]}},
    "env": {"type": "object", "additionalProperties": {"type": "string"}},
    "jobs": {"type": "object", "minProperties": 1, "additionalProperties": {
        "type": "object", "required": ["runs-on", "steps"], "additionalProperties": False, "properties": {
            "runs-on": {"type": "string"}, "timeout-minutes": {"type": "integer", "minimum": 1},
            "steps": {"type": "array", "minItems": 1, "items": _STEP}}}}}}


def _workflow() -> dict:
    # YAML 1.1 reads the key `on` as True; GitHub reads it as the string "on"
    flow = yaml.safe_load(WORKFLOW.read_text())
    return {("on" if k is True else k): v for k, v in flow.items()}


def test_workflow_matches_the_schema_of_its_keys():
    flow = _workflow()
    jsonschema.validate(flow, SCHEMA)
    assert "push" in flow["on"]
    with pytest.raises(jsonschema.ValidationError):  # the schema can fail: a step with neither uses nor run
        jsonschema.validate({**flow, "jobs": {"grade": {"runs-on": "x", "steps": [{"name": "nothing"}]}}},
                            SCHEMA)


def test_workflow_steps_run_here(tmp_path):
    flow = _workflow()
    steps = flow["jobs"]["grade"]["steps"]
    install = next(s["run"] for s in steps if s.get("name", "").startswith("Install"))
    assert install.startswith("make setup") and "\nsetup:" in (ROOT / "Makefile").read_text()
    env = {**os.environ, **flow["env"], "PYTHONPATH": str(ROOT),
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    grade = next(s["run"] for s in steps if s.get("name", "").startswith("Grade"))
    done = subprocess.run(["bash", "-ec", grade], cwd=tmp_path, env=env, capture_output=True, text=True, timeout=180)
    assert done.returncode in (0, 1), done.stdout + done.stderr  # 1: the stub's tests fail, as they should
    results = strict_json.loads((tmp_path / "results.json").read_text())
    assert results["tests"] and (tmp_path / "report.html").is_file()
    uploaded = next(s for s in steps if s.get("uses", "").startswith("actions/upload-artifact"))
    assert set(uploaded["with"]["path"].split()) == {"results.json", "report.html"}
