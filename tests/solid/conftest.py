"""Fixtures for 07_solid: a Prober on the session's context, a grader in one worker (solid_files.py: the hook files)."""

from __future__ import annotations

import pytest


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
