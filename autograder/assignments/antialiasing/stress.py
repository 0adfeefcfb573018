"""06_antialiasing's stress groups (`texgl stress`): filter_weight at its support's edges and far outside
(stress_filters.py), the three sample patterns over counts, pixel counts and seeds (stress_patterns.py), resolve_pixel
and adaptive_level on sample stores built here (stress_resolve.py), each against the float64 oracle (oracle.py)."""

from __future__ import annotations

from autograder.assignments.antialiasing.stress_filters import filter_cases, filter_inside_cases
from autograder.assignments.antialiasing.stress_patterns import pattern_cases
from autograder.assignments.antialiasing.stress_resolve import adaptive_cases, resolve_cases, resolve_dense_cases

STRESS = {
    "filter_weight": filter_cases,
    "regular_pattern": lambda: pattern_cases("regular_pattern"),
    "jittered_pattern": lambda: pattern_cases("jittered_pattern"),
    "random_pattern": lambda: pattern_cases("random_pattern"),
    "resolve_pixel": resolve_cases,
    "adaptive_level": adaptive_cases,
}
# the READMEs' maxima: the tests' domains with 20 to 50 times the points (the full run only)
LARGE = {"filter_weight": lambda: filter_inside_cases(200_000), "resolve_pixel": resolve_dense_cases}
