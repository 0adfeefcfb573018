"""Each submission's status (autograder/status.py): the rules on their own (no GL), the grader's own failure
and an interrupted grading in grade-batch's unit (no GL: the grading is replaced), and one real grading of
01_mapping whose hook loops without end, in a folder whose name and whose other file are not UTF-8: "timed
out", never full marks, and every report written with the names escaped."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from autograder import status
from autograder.batch import run, store
from framework import strict_json
from framework.hooks import SOLUTIONS
from framework.shaders.loop_guard import guard_loops

ENDLESS = "float k = p.x;\n    while (k > -1e30) { k = k + 1.0; }\n    return (p.xy + 1.0) * 0.5;"


def _of(**kw):
    args = dict(expected=["mapping.glsl"], present=["mapping.glsl"], entries=1, collected=11, finished=11,
                pytest_exit=1, timed_out=[], broken={})
    return status.of_grading(**{**args, **kw})


def test_status_rules():
    assert _of() == status.Status("graded")
    assert _of(present=[], entries=0).status == "empty"
    assert _of(present=[], entries=2) == status.Status("not a submission", "none of the expected files (mapping.glsl)")
    assert _of(finished=7).status == "grader error" and "4 of 11 tests have no result" in _of(finished=7).reason
    assert _of(pytest_exit=2).status == "grader error"  # interrupted: never final
    assert _of(timed_out=["render planar took longer than 20 s: the worker was killed"]).status == "timed out"
    assert _of(broken={"mapping.glsl does not compile": "0:3(1): error"}) == status.Status(
        "does not compile", "mapping.glsl does not compile")


def test_loop_guard_wraps_every_loop_condition_and_keeps_lines():
    text = ("for (int i = 0; i < f(a, (b)); ++i) x; // while (c)\nfor (;;) {\n  while (k > 0.0) k -= 1.0;\n}\n"
            "do { x++; } while (x < 3 && (y > 2));\n/* for (a; b; c) */ float forx = whilex(3);\n")
    out = guard_loops(text)
    assert out.count("\n") == text.count("\n")
    assert out.splitlines() == [
        "for (int i = 0; texgl_loop( i < f(a, (b))); ++i) x; // while (c)", "for (; texgl_loop(true);) {",
        "  while (texgl_loop(k > 0.0)) k -= 1.0;", "}", "do { x++; } while (texgl_loop(x < 3 && (y > 2)));",
        "/* for (a; b; c) */ float forx = whilex(3);"]


def _job(tmp_path: Path, name: str = "ann") -> run.Job:
    folder = tmp_path / "class" / name
    folder.mkdir(parents=True)
    return run.Job(name, str(folder), "", "d1", "01_mapping", False, str(tmp_path / "out"), 60.0)


class _NoSandbox:
    """What grade_one sets on its worker's sandbox, for a grading that is replaced."""
    compile_s = 0.0
    run_timeout = 0.0


def test_a_grader_failure_is_a_grader_error_row_graded_again_on_resume(tmp_path, monkeypatch):
    import autograder.grade

    def broken(*args, **kwargs):
        raise RuntimeError("pytest could not run the tests")

    monkeypatch.setattr(autograder.grade, "grade", broken)
    monkeypatch.setattr(run, "_sandbox", _NoSandbox)
    record = run.grade_one(_job(tmp_path))
    assert record["status"] == "grader error" and "RuntimeError: pytest could not run" in record["error"]
    kept = store.Store(tmp_path / "out")
    assert kept.record("ann")["status"] == "grader error" and not kept.done("ann", "d1")


def test_an_interrupted_grading_leaves_no_record(tmp_path, monkeypatch):
    import autograder.grade
    from autograder.grade import GradeResult

    monkeypatch.setattr(autograder.grade, "grade", lambda *a, **k: GradeResult("01_mapping", "ann", [], 1.0, pytest_exit=2))
    monkeypatch.setattr(run, "_sandbox", _NoSandbox)
    with pytest.raises(run.Stopped):
        run.grade_one(_job(tmp_path))
    assert not (tmp_path / "out" / "students" / "ann").exists()
    assert not list((tmp_path / "out" / "students").glob(".tmp.*"))


@pytest.mark.gl
def test_an_endless_loop_times_out_and_odd_names_are_escaped(tmp_path):
    from autograder.grade import grade
    from autograder.report import write_html, write_results

    folder = tmp_path / os.fsdecode(b"caf\xe9")  # Latin-1: not UTF-8
    folder.mkdir()
    solution = (SOLUTIONS / "01_mapping" / "mapping.glsl").read_text()
    assert "return (p.xy + 1.0) * 0.5;" in solution
    (folder / "mapping.glsl").write_text(solution.replace("return (p.xy + 1.0) * 0.5;", ENDLESS))
    (folder / os.fsdecode(b"notes\xff.glsl")).write_text("not a hook file")
    result = grade("01_mapping", folder, artifacts=tmp_path / "art")
    assert result.status == "timed out" and "planar_uv" in result.status_reason
    assert result.score < result.max_score
    [planar] = [o for o in result.outcomes if o.nodeid.endswith("test_planar_uv")]
    assert planar.timed_out and planar.score == 0 and "LoopBudgetExceeded" in planar.message
    write_html(result, tmp_path / "report.html")
    write_results(result, tmp_path / "results.json")
    page = (tmp_path / "report.html").read_text(encoding="utf-8")  # strict: the page is UTF-8
    assert "caf\\xe9" in page and "notes\\xff.glsl" in page and "Status: <b>timed out</b>" in page
    results = strict_json.loads((tmp_path / "results.json").read_text(encoding="utf-8"))
    assert results["extra_data"]["status"] == "timed out" and "notes\\xff.glsl" in results["output"]
    shutil.rmtree(folder)
