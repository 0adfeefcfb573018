"""Partial credit by input class: a failing partial_credit test keeps the fraction of its input classes that
have no wrong input, and at most half of its points.

Why classes and a cap: scored by the fraction of accepted rows, a hook wrong on a whole class of valid inputs
(a quadrant, the negative coordinates, one wrap mode, the border) kept most of its points (a quarter-turn error
in one quadrant cost 0.49 of 20), because the grids hold many rows where the mistake does not show. A class is
all or nothing, and any wrong class costs at least half the test's points; a test's probe without classes is
one class."""

from __future__ import annotations

from typing import Sequence

from autograder.expect import Verdict

CAP = 0.5  # the most a test keeps while any of its classes has a wrong input


def class_results(verdicts: Sequence[Verdict]) -> dict[str, bool]:
    """class name → wrong (True when any of its rows was rejected), over every verdict of one test."""
    wrong: dict[str, bool] = {}
    for k, v in enumerate(verdicts):
        results = v.classes or ()
        if not results:
            wrong[f"probe {k + 1}"] = wrong.get(f"probe {k + 1}", False) or not v.passed
        for c in results:
            wrong[c.name] = wrong.get(c.name, False) or c.wrong > 0
    return wrong


def partial_credit(verdicts: Sequence[Verdict]) -> tuple[float, str]:
    """(the fraction of the points kept, the message's first line)."""
    wrong = class_results(verdicts)
    bad = [name for name, w in wrong.items() if w]
    if not bad:
        return 1.0, "all input classes right"
    clean = len(wrong) - len(bad)
    fraction = min(CAP, clean / len(wrong))
    return fraction, (f"partial credit: {clean} of {len(wrong)} input classes without a wrong input "
                      f"(wrong: {'; '.join(bad)}), {fraction:.0%} of the points (at most {CAP:.0%} while a class "
                      "has a wrong input)")
