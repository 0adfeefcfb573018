"""Fixtures for 07_solid: the solution's hook file, a Prober on the session's context, a grader in one worker."""

from __future__ import annotations

from pathlib import Path

import pytest

from framework.hooks import SOLUTIONS

SOLUTION = SOLUTIONS / "07_solid" / "solid.glsl"
GL_VOLUME = Path(__file__).parent / "gl_volume.glsl"


@pytest.fixture(scope="session")
def prober(gl_context):
    from framework.probe import Prober

    return Prober(gl_context.gl)


@pytest.fixture(scope="module")
def grade_07(tmp_path_factory):
    """grade_07(folder, hidden=True) → GradeResult of 07_solid, in one worker per test module."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    art = tmp_path_factory.mktemp("artifacts")
    with Sandbox() as sb:
        yield lambda folder, hidden=True: grade("07_solid", folder, hidden=hidden, sandbox=sb, artifacts=art)


def edited(folder: Path, edits: list[tuple[str, str]]) -> Path:
    """A hook folder holding the solution's solid.glsl with `edits` made (each old text must occur once)."""
    text = SOLUTION.read_text()
    for old, new in edits:
        if text.count(old) != 1:
            raise AssertionError(f"solid.glsl: the edit no longer applies ({text.count(old)} matches): {old!r}")
        text = text.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "solid.glsl").write_text(text)
    return folder
