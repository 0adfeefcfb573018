"""Fixtures for 05_environment's project tests: the solution's hook file, and one grading worker per
module (each submission's shaders stay compiled in it)."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.environment.env_support import HOOK_FILE, SOLUTION_DIR
from tests.grading import module_grader


@pytest.fixture(scope="session")
def glsl() -> Path:
    return SOLUTION_DIR / HOOK_FILE


grade_05 = module_grader("05_environment", "grade_05")
