"""Fixtures for 06_antialiasing: a grader on one sandbox for the module (its worker keeps each submission's
programs; llvmpipe's code adds up), a Prober on the session's context."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="module")
def grade_06(tmp_path_factory):
    """grade_06(folder, hidden=True) → GradeResult of 06_antialiasing."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    art = tmp_path_factory.mktemp("artifacts")
    with Sandbox() as sb:
        yield lambda folder, hidden=True: grade("06_antialiasing", folder, hidden=hidden, sandbox=sb, artifacts=art)
