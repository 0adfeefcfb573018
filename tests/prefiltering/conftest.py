"""Fixtures for 03_prefiltering: the solution's and the stubs' hook files, a grader in one worker."""

from __future__ import annotations

from pathlib import Path

import pytest

from framework.hooks import ASSIGNMENTS, SOLUTIONS, load_python
from tests.grading import module_grader

SOLUTION_DIR = SOLUTIONS / "03_prefiltering"
STUB_DIR = ASSIGNMENTS / "03_prefiltering"


@pytest.fixture(scope="session")
def solution():
    """The solution's prefilter.py, as a module."""
    return load_python(SOLUTION_DIR / "prefilter.py")


@pytest.fixture(scope="session")
def glsl() -> Path:
    return SOLUTION_DIR / "prefilter.glsl"


grade_03 = module_grader("03_prefiltering", "grade_03")
