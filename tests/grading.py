"""A fixture factory for the assignments' test folders: grading submissions in one sandbox per test module."""

from __future__ import annotations

import pytest


def module_grader(assignment: str, name: str):
    """A fixture `name`: name(folder, hidden=True, select=None) → the GradeResult of `assignment`, in one worker per test module
    (each submission's shaders stay compiled in it: llvmpipe's code adds up)."""

    @pytest.fixture(scope="module", name=name)
    def grader(tmp_path_factory):
        from autograder.grade import grade
        from autograder.sandbox import Sandbox

        artifacts = tmp_path_factory.mktemp("artifacts")
        with Sandbox() as sandbox:
            yield lambda folder, hidden=True, select=None: grade(assignment, folder, hidden=hidden, sandbox=sandbox,
                                                                 artifacts=artifacts, select=select)
    return grader
