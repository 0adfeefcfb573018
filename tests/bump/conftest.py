"""Fixtures for 04_bump: the solution's hook folder, a Prober on the session's context, a grader in one worker."""

from __future__ import annotations

import pytest

from framework.hooks import SOLUTIONS

SOLUTION_DIR = SOLUTIONS / "04_bump"


@pytest.fixture(scope="session")
def prober(gl_context):
    from framework.probe import Prober

    return Prober(gl_context.gl)


@pytest.fixture(scope="module")
def grade_04(tmp_path_factory):
    """grade_04(folder, hidden=True) → GradeResult of 04_bump, in one worker per test module."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    art = tmp_path_factory.mktemp("artifacts")
    with Sandbox() as sb:
        yield lambda folder, hidden=True: grade("04_bump", folder, hidden=hidden, sandbox=sb, artifacts=art)
