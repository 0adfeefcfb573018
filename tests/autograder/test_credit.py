"""Partial credit by input class (autograder/credit.py): a class is all or nothing, and a test with a wrong
class keeps at most half of its points. No GL: verdicts are built here."""

from __future__ import annotations

import numpy as np

from autograder.credit import CAP, partial_credit
from autograder.expect import ClassResult, Verdict


def verdict(wrong_by_class: dict[str, int], rows: int = 10) -> Verdict:
    classes = tuple(ClassResult(name, rows, wrong) for name, wrong in wrong_by_class.items())
    accepted = np.ones(rows * len(classes), bool)
    accepted[: sum(wrong_by_class.values())] = False
    return Verdict(accepted, "", classes)


def test_a_whole_class_wrong_costs_at_least_half():
    quadrants = {"x > 0, y > 0": 0, "x < 0, y > 0": 0, "x < 0, y < 0": 10, "x > 0, y < 0": 0}
    fraction, text = partial_credit([verdict(quadrants)])
    assert fraction == CAP == 0.5
    assert "x < 0, y < 0" in text and "3 of 4" in text


def test_one_wrong_row_makes_its_class_wrong():
    fraction, _ = partial_credit([verdict({"a": 1, "b": 0, "c": 0, "d": 0, "e": 0, "f": 0})])
    assert fraction == CAP  # 5/6 clean, capped


def test_the_share_of_clean_classes_below_the_cap():
    fraction, _ = partial_credit([verdict({"a": 3, "b": 2, "c": 0, "d": 5})])
    assert fraction == 0.25


def test_all_clean_is_full_marks_and_probes_without_classes_count_as_one():
    assert partial_credit([verdict({"a": 0, "b": 0})])[0] == 1.0
    bare_wrong = Verdict(np.array([True, False]), "")
    bare_right = Verdict(np.array([True, True]), "")
    assert partial_credit([bare_wrong, bare_right])[0] == 0.5
    assert partial_credit([bare_wrong])[0] == 0.0
