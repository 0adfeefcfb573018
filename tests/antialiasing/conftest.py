"""Fixtures for 06_antialiasing: a grader on one sandbox for the module (its worker keeps each submission's
programs; llvmpipe's code adds up)."""

from __future__ import annotations

from tests.grading import module_grader


grade_06 = module_grader("06_antialiasing", "grade_06")
