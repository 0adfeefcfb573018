"""The autograder on known submissions: solutions 100 %, stubs 0 % and all "not implemented", correct
alternatives 100 %; reports valid (results.json against Gradescope's schema, JUnit, HTML); references current;
the sandbox's own tests are in test_sandbox.py."""

from __future__ import annotations

import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from autograder.assignments import names
from framework import strict_json
from framework.hooks import ASSIGNMENTS, ROOT, SOLUTIONS

pytestmark = pytest.mark.gl
ALTERNATIVES = ROOT / "tests" / "solutions" / "alternatives"
ASSIGNMENT_NAMES = ["01_mapping", "02_reconstruction", "03_prefiltering"]
EVERY_ASSIGNMENT = names()  # each has references
HOOK_FILE = {"01_mapping": "mapping.glsl", "02_reconstruction": "reconstruction.glsl"}


@pytest.mark.parametrize("assignment", ASSIGNMENT_NAMES)
def test_solutions_score_100(graded, assignment):
    r = graded(assignment, SOLUTIONS / assignment)
    bad = [(o.nodeid, o.status, o.message) for o in r.outcomes if o.status != "passed"]
    assert not bad and r.percent == 100.0
    assert any(o.hidden for o in r.outcomes) and any(o.images for o in r.outcomes)


@pytest.mark.parametrize("assignment", ASSIGNMENT_NAMES)
def test_stubs_score_0_not_implemented(graded, assignment):
    r = graded(assignment, ASSIGNMENTS / assignment)
    assert r.score == 0 and r.outcomes
    assert {o.status for o in r.outcomes} == {"not_implemented"}, [(o.nodeid, o.status) for o in r.outcomes]


def test_prefiltering_partial_stub_is_not_implemented_only_where_stubbed(graded):
    """03 with its GLSL hooks done and its numpy hooks still stubs: probes pass, builders and the renders that
    need them are "not implemented", not failed."""
    r = graded("03_prefiltering", files={"prefilter.glsl": (SOLUTIONS / "03_prefiltering" / "prefilter.glsl").read_text(),
                                         "prefilter.py": (ASSIGNMENTS / "03_prefiltering" / "prefilter.py").read_text()})
    by = r.by_name()
    assert by["test_mip_level_random"].status == "passed" and by["test_sample_trilinear[repeat]"].status == "passed"
    assert by["test_build_mip_pyramid_square"].status == "not_implemented"
    assert by["test_render_prefiltered[trilinear_plane]"].status == "not_implemented"
    assert not [o.nodeid for o in r.outcomes if o.status in ("failed", "error")]


ALTS = sorted(ALTERNATIVES.glob("*.glsl")) if ALTERNATIVES.is_dir() else []


@pytest.mark.parametrize("alt", ALTS, ids=[p.stem for p in ALTS])
def test_correct_alternatives_score_100(graded, alt):
    assignment = "01_mapping" if alt.name.startswith("mapping") else "02_reconstruction"
    r = graded(assignment, files={HOOK_FILE[assignment]: alt.read_text()})
    bad = [(o.nodeid, o.message) for o in r.outcomes if o.status != "passed"]
    assert not bad, bad


def test_results_json_matches_gradescope_schema(graded, tmp_path):
    import jsonschema

    from autograder.report import write_results

    schema = json.loads((ROOT / "autograder" / "schemas" / "gradescope_results.schema.json").read_text())
    for sub in (SOLUTIONS / "01_mapping", ASSIGNMENTS / "01_mapping"):
        write_results(graded("01_mapping", sub), tmp_path / "results.json")
        data = strict_json.loads((tmp_path / "results.json").read_text())
        jsonschema.validate(data, schema)
    assert data["score"] == 0 and all(t["status"] == "failed" for t in data["tests"])
    assert all(t["output"].startswith("not implemented") for t in data["tests"])
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**data, "tests": [{**data["tests"][0], "status": "not_implemented"}]}, schema)


def test_junit_and_html(graded, tmp_path):
    from autograder.report import write_html, write_junit

    r = graded("02_reconstruction", ASSIGNMENTS / "02_reconstruction")
    write_junit(r, tmp_path / "j.xml")
    suite = ET.parse(tmp_path / "j.xml").getroot().find("testsuite")
    assert int(suite.get("tests")) == len(r.outcomes) == len(suite.findall("testcase"))
    write_html(r, tmp_path / "r.html")
    text = (tmp_path / "r.html").read_text()
    assert "data:image/png;base64," in text and "http://" not in text and "https://" not in text
    assert text.count("not implemented") >= len(r.outcomes)


@pytest.mark.parametrize("assignment", EVERY_ASSIGNMENT)
def test_references_are_current(sandbox, assignment):
    from autograder import references

    assert references.check(assignment, sandbox) == []


def test_partial_credit_scores_fraction(graded):
    text = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
    r = graded("01_mapping", files={"mapping.glsl": text.replace("p.y >= 0.0 ? a : 1.0 - a", "a")})
    o = r.by_name()["test_cylinder_uv_circle"]
    assert o.status == "failed" and 0 < o.score < o.points and "partial credit" in o.message


def test_compile_error_is_a_failure_naming_the_line(graded):
    text = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
    r = graded("01_mapping", files={"mapping.glsl": text.replace("return (p.xy + 1.0) * 0.5;", "return p.xy +;")})
    o = r.by_name()["test_planar_uv"]
    assert o.status == "failed" and "mapping.glsl" in o.message


def test_grade_cli_exit_codes(tmp_path):
    import subprocess
    import sys

    def run(*args):
        return subprocess.run([sys.executable, "-m", "framework.cli", "grade", *args], capture_output=True,
                              text=True, cwd=tmp_path).returncode

    assert run("01_mapping", "--submission", str(SOLUTIONS / "01_mapping"), "--results", "r.json") == 0
    assert (tmp_path / "r.json").is_file()
    assert run("01_mapping") == 1  # the stubs
    assert run("no_such_assignment") == 2
    assert run("01_mapping", "--submission", str(tmp_path / "missing")) == 2


def test_grade_k_runs_the_matching_tests_alone_and_says_so(sandbox, graded):
    from autograder.grade import grade

    whole = graded("01_mapping", SOLUTIONS / "01_mapping")
    r = grade("01_mapping", SOLUTIONS / "01_mapping", hidden=True, sandbox=sandbox, select="cylinder and not render")
    names = set(r.by_name())
    assert names == {n for n in whole.by_name() if "cylinder" in n and "render" not in n} and len(names) >= 3
    assert r.status == "graded" and r.score == r.max_score < whole.max_score
    assert f"-k 'cylinder and not render': {len(names)} of {len(whole.outcomes)} tests ran" in " ".join(r.warnings)


@pytest.mark.parametrize("expression,says", [
    ("nothing_here", "'nothing_here' matches no test of 01_mapping; its tests: test_cylinder_uv_circle, "),
    ("a and (", "Wrong expression passed to '-k': a and ("),
])
def test_grade_k_that_selects_nothing_is_bad_input_naming_k(tmp_path, expression, says):
    import subprocess

    done = subprocess.run([sys.executable, "-m", "framework.cli", "grade", "01_mapping", "-k", expression],
                          capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    [line] = [l for l in done.stderr.splitlines() if l.strip()]
    assert line.startswith("texgl: error: -k: ") and says in line, done.stderr




LEVEL_RHO = "float rho = max(length(dst_dx * size), length(dst_dy * size));"
LEGAL_LEVELS = {  # both ends of GL's legal interval for λ (dEQP's bounds): correct, so 100 %, images included
    "upper bound m_u + m_v": "vec2 ax = abs(dst_dx * size), ay = abs(dst_dy * size); "
                             "float rho = max(ax.x + ax.y, ay.x + ay.y);",
    "lower bound max(m_u, m_v)": "vec2 ax = abs(dst_dx * size), ay = abs(dst_dy * size); "
                                 "float rho = max(max(ax.x, ax.y), max(ay.x, ay.y));",
}


@pytest.mark.parametrize("name", list(LEGAL_LEVELS))
def test_prefiltering_legal_level_formulas_score_100(graded, name):
    folder = SOLUTIONS / "03_prefiltering"
    glsl = (folder / "prefilter.glsl").read_text()
    assert LEVEL_RHO in glsl
    r = graded("03_prefiltering", files={"prefilter.glsl": glsl.replace(LEVEL_RHO, LEGAL_LEVELS[name]),
                                         "prefilter.py": (folder / "prefilter.py").read_text()})
    bad = [(o.nodeid, o.message[:300]) for o in r.outcomes if o.status != "passed"]
    assert not bad, bad
