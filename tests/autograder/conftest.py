"""Autograder tests share one worker (a Sandbox) for the session: each grading run loads its submission
into it, so the suite pays for one process start and one GL context."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def sandbox():
    from autograder.sandbox import Sandbox

    with Sandbox() as sb:
        yield sb


@pytest.fixture(scope="session")
def graded(sandbox, tmp_path_factory):
    """graded(assignment, folder=None, files=None, hidden=True) → GradeResult (public, + hidden unless
    hidden=False), cached per input."""
    from autograder.grade import grade

    cache = {}
    art = tmp_path_factory.mktemp("artifacts")

    def run(assignment, folder=None, files=None, hidden=True):
        key = (assignment, str(folder), tuple(sorted(files.items())) if files else None, hidden)
        if key not in cache:
            cache[key] = grade(assignment, folder, hidden=hidden, sandbox=sandbox, artifacts=art, files=files)
        return cache[key]

    return run


@pytest.fixture
def reachable_dir():
    """A folder every user can read (a submission a non-root grader reads), removed afterwards."""
    import shutil
    import tempfile
    from pathlib import Path

    folder = Path(tempfile.mkdtemp(prefix="texgl-test-sub-"))
    folder.chmod(0o755)
    yield folder
    shutil.rmtree(folder, ignore_errors=True)
