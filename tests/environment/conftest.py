"""Fixtures for 05_environment's project tests: the solution's hook file, a Prober on the session's context, and one
grading worker per module (each submission's shaders stay compiled in it)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.environment.env_support import HOOK_FILE, SOLUTION_DIR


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

