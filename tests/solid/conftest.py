"""Fixtures for 07_solid: a grader in one worker (the Prober: tests/conftest.py) (solid_files.py: the hook files)."""

from __future__ import annotations

from tests.grading import module_grader


grade_07 = module_grader("07_solid", "grade_07")
