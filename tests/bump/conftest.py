"""Fixtures for 04_bump: the solution's hook folder, a grader in one worker (the Prober: tests/conftest.py)."""

from __future__ import annotations

from framework.hooks import SOLUTIONS
from tests.grading import module_grader

SOLUTION_DIR = SOLUTIONS / "04_bump"


grade_04 = module_grader("04_bump", "grade_04")
