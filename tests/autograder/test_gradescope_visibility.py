"""results.json's visibility (Gradescope's Autograder Specifications, "Controlling Test Case Visibility": "If test
cases are hidden, students will not be able to see their total score"): nothing a student sees before publication
holds a hidden test's result, and the instructor's notes (the sandbox level, its warnings) are not in it. No GL:
a GradeResult is built here."""

from __future__ import annotations

from autograder.grade import GradeResult
from autograder.plugin import Outcome
from autograder.report import results_json


def outcome(name: str, score: float, hidden: bool, message: str = "") -> Outcome:
    return Outcome(nodeid=f"test_x.py::{name}", name=name, assignment="01_mapping", points=2.0,
                   visibility="after_published" if hidden else "visible", hidden=hidden, partial=False,
                   status="passed" if score == 2.0 else "failed", score=score, message=message)


def result() -> GradeResult:
    return GradeResult("01_mapping", "s", [outcome("test_public", 2.0, False),
                                           outcome("test_broken", 0.0, False, "probe: mapping.glsl does not compile "
                                                   "(the message is at the top of the report)"),
                                           outcome("test_secret", 0.0, True)], 1.0,
                       warnings=["the network is not contained (no user namespace)",
                                 "submission: planar_uv.glsl is not a hook file (mapping.glsl is)"],
                       isolation="uid-fallback",
                       broken={"mapping.glsl does not compile": "0:12(3): error: syntax error"})


def test_nothing_shown_at_once_reveals_a_hidden_test():
    data = results_json(result())
    assert data["visibility"] == "after_published" and data["stdout_visibility"] == "hidden"
    by_name = {t["name"]: t for t in data["tests"]}
    assert by_name["test_secret"]["visibility"] == "after_published"
    assert by_name["test_public"]["visibility"] == "visible"
    assert "2 / 4" in data["output"] and "2 / 6" not in data["output"]  # the visible tests' score only


def test_the_instructors_notes_stay_out_of_the_students_output():
    data = results_json(result())
    shown = data["output"] + "".join(t["output"] for t in data["tests"] if t["visibility"] == "visible")
    assert "network" not in shown and "uid-fallback" not in shown
    assert "planar_uv.glsl is not a hook file" in data["output"]  # about the student's own files: theirs
    assert data["extra_data"]["isolation"] == "uid-fallback"


def test_a_compile_error_reaches_the_student_through_the_visible_tests_it_fails():
    by_name = {t["name"]: t for t in results_json(result())["tests"]}
    assert "0:12(3): error: syntax error" in by_name["test_broken"]["output"]
    assert "syntax error" not in by_name["test_public"]["output"]
