"""assignments/ is what `texgl handout --stubs` makes of solutions/ (not stale), and the generator's
guards: markers that do not pair up, and a student's edits, which are never overwritten without force."""

from __future__ import annotations

import shutil

import pytest
from solution_probes import ASSIGNMENTS, SOLUTIONS

from framework import handout
from framework.errors import TexglError

NAMES = ["01_mapping", "02_reconstruction"]  # the assignments these tests cover


@pytest.mark.parametrize("name", NAMES)
def test_assignments_are_not_stale(name):
    assert handout.stale(SOLUTIONS / name, ASSIGNMENTS / name) == [], "run: texgl handout --stubs"


@pytest.mark.parametrize("name", NAMES)
def test_stubs_keep_prompts_and_drop_the_solution(name):
    for rel, text in handout.generate(SOLUTIONS / name).files.items():
        if rel.endswith(".glsl"):
            assert "BEGIN SOLUTION" not in text and "END SOLUTION" not in text
            assert "TEXGL_TODO" in text and "// TODO" in text


@pytest.mark.parametrize("text, line, what", [
    ("a\n// BEGIN SOLUTION\n// BEGIN SOLUTION\n// END SOLUTION\n", 3, "inside"),
    ("a\n// BEGIN SOLUTION\nx\n", 2, "never closed"),
    ("a\nb\n// END SOLUTION\n", 3, "without a BEGIN"),
])
def test_bad_markers_name_the_line(tmp_path, text, line, what):
    path = tmp_path / "hook.glsl"
    path.write_text(text)
    with pytest.raises(TexglError) as info:
        handout.generate(tmp_path)
    assert info.value.where == f"line {line}" and what in str(info.value) and "hook.glsl" in str(info.value)


def test_write_refuses_to_overwrite_a_students_work(tmp_path):
    solution, assignment = tmp_path / "solutions" / "01_mapping", tmp_path / "assignments" / "01_mapping"
    shutil.copytree(SOLUTIONS / "01_mapping", solution, ignore=shutil.ignore_patterns("images"))
    assert "mapping.glsl" in handout.write(solution, assignment)
    assert handout.stale(solution, assignment) == []
    student = assignment / "mapping.glsl"
    student.write_text(student.read_text().replace("return TEXGL_TODO(vec2(0.0));", "return vec2(0.5);", 1))
    (solution / "mapping.glsl").write_text((solution / "mapping.glsl").read_text() + "\n// a new line\n")
    with pytest.raises(TexglError) as info:
        handout.write(solution, assignment)
    assert "mapping.glsl" in str(info.value) and "--force" in str(info.value)
    assert "vec2(0.5)" in student.read_text()  # untouched
    handout.write(solution, assignment, force=True)
    assert "vec2(0.5)" not in student.read_text() and handout.stale(solution, assignment) == []


def test_write_updates_files_nobody_edited(tmp_path):
    solution, assignment = tmp_path / "s", tmp_path / "a"
    shutil.copytree(SOLUTIONS / "02_reconstruction", solution, ignore=shutil.ignore_patterns("images"))
    handout.write(solution, assignment)
    (solution / "reconstruction.glsl").write_text((solution / "reconstruction.glsl").read_text() + "\n// more\n")
    assert handout.write(solution, assignment) == ["reconstruction.glsl"]


def test_images_are_copied_byte_for_byte(tmp_path):
    solution, assignment = tmp_path / "s", tmp_path / "a"
    shutil.copytree(SOLUTIONS / "01_mapping", solution)
    handout.write(solution, assignment)
    for png in (solution / "images").glob("*.png"):
        assert (assignment / "images" / png.name).read_bytes() == png.read_bytes()
    (solution / "images" / "sphere.png").write_bytes(b"\x89PNG changed")
    assert handout.stale(solution, assignment) == ["images/sphere.png"]
