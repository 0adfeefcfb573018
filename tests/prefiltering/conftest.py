"""Fixtures for 03_prefiltering: the solution's and the stubs' hook files, a Prober on the session's context."""

from __future__ import annotations

from pathlib import Path

import pytest

from framework.hooks import ASSIGNMENTS, SOLUTIONS, load_python

SOLUTION_DIR = SOLUTIONS / "03_prefiltering"
STUB_DIR = ASSIGNMENTS / "03_prefiltering"


@pytest.fixture(scope="session")
def solution():
    """The solution's prefilter.py, as a module."""
    return load_python(SOLUTION_DIR / "prefilter.py")


@pytest.fixture(scope="session")
def glsl() -> Path:
    return SOLUTION_DIR / "prefilter.glsl"


@pytest.fixture(scope="session")
def prober(gl_context):
    from framework.probe import Prober

    return Prober(gl_context.gl)


@pytest.fixture(scope="module")
def grade_03(tmp_path_factory):
    """grade_03(folder, hidden=True) → GradeResult of 03_prefiltering (public tests, and the hidden ones), in one
    worker per test module (each submission's shaders stay compiled in it: llvmpipe's code adds up)."""
    from autograder.grade import grade
    from autograder.sandbox import Sandbox

    art = tmp_path_factory.mktemp("artifacts")
    with Sandbox() as sb:
        yield lambda folder, hidden=True: grade("03_prefiltering", folder, hidden=hidden, sandbox=sb, artifacts=art)
