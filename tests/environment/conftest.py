"""Fixtures for 05_environment's project tests: the solution's hook file, a Prober on the session's context, and one
grading worker per module (each submission's shaders stay compiled in it)."""

from __future__ import annotations

from pathlib import Path

import pytest

from framework.hooks import ASSIGNMENTS, SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "05_environment"
STUB_DIR = ASSIGNMENTS / "05_environment"
HOOK_FILE = "environment.glsl"


@pytest.fixture(scope="session")
def glsl() -> Path:
    return SOLUTION_DIR / HOOK_FILE


@pytest.fixture(scope="session")
def prober(gl_context):
    from framework.probe import Prober

    return Prober(gl_context.gl)


@pytest.fixture(scope="module")
def grade_05(tmp_path_factory):
    """grade_05(folder, hidden=True) → GradeResult of 05_environment, in one worker per test module."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    art = tmp_path_factory.mktemp("artifacts")
    with Sandbox() as sb:
        yield lambda folder, hidden=True: grade("05_environment", folder, hidden=hidden, sandbox=sb, artifacts=art)


def write_hooks(folder: Path, edits: list[tuple[str, str]]) -> Path:
    """The solution's hook file with `edits` (text in the solution → its replacement) applied, in `folder`."""
    text = (SOLUTION_DIR / HOOK_FILE).read_text()
    for old, new in edits:
        assert text.count(old) == 1, f"not exactly once in the solution: {old!r}"
        text = text.replace(old, new)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / HOOK_FILE).write_text(text)
    return folder
