"""The grader's statistics for the sample patterns: the KS and χ² p-values against scipy's, every correct pattern
accepted (the solution on many seeds, other correct generators), wrong ones rejected with the mistake named."""

from __future__ import annotations

import numpy as np
import pytest

from autograder.assignments.antialiasing import checks as aa
from autograder.assignments.antialiasing.checks import ALPHA, chi2_sf, judge_pattern, ks_uniform
from framework.hooks import SOLUTIONS, load_python

patterns = load_python(SOLUTIONS / "06_antialiasing" / "patterns.py")


def test_p_values_agree_with_scipy():
    stats = pytest.importorskip("scipy.stats", reason="scipy is the dev extra's (pip install -e '.[dev]')")
    rng = np.random.default_rng(0)
    for n in (400, 6400):  # the grader's sizes (400 pixels × the samples): the asymptotic p is then within 0.02
        x = rng.random(n) ** 1.05  # slightly off uniform
        d, p = ks_uniform(x)
        ref = stats.kstest(x, "uniform")
        assert d == pytest.approx(ref.statistic, rel=1e-12) and p == pytest.approx(ref.pvalue, abs=0.02)
    for dof in (15, 63, 240):
        for q in (0.5, 0.05, 1e-3):
            x = stats.chi2.isf(q, dof)
            assert chi2_sf(x, dof) == pytest.approx(q, rel=0.05, abs=2e-4)


@pytest.mark.parametrize("name,n", [("jittered", 2), ("jittered", 4), ("random", 16), ("random", 1)])
def test_the_solution_passes_on_many_seeds(name, n):
    """At α = 1e-4 each of the 6 statistics rejects a correct pattern once in 10,000: about 0.06 % of seeds. Measured
    with 4 statistics on seeds 0 … 999: 1 rejected (seed 248) for jittered 4×4 and random 16, none for jittered 2×2;
    at α = 1e-3, 2 (105, 248). Seeds 0 … 199 here, and the grader's own (11, 12, 41 … 43) are among the accepted."""
    make = getattr(patterns, f"{name}_pattern")
    bad = [seed for seed in range(200) if judge_pattern(name, make(n, 400, seed), n, 400)]
    assert not bad, f"{name} rejected on seeds {bad}"


def test_other_correct_generators_pass():
    rng = np.random.default_rng(5)
    halton_free = rng.permutation(16)  # strata in any order
    strata = np.stack(np.meshgrid(np.arange(4), np.arange(4)), -1).reshape(-1, 2)[halton_free]
    jittered = (strata[None] + rng.uniform(size=(400, 16, 2))) / 4
    assert not judge_pattern("jittered", jittered, 4, 400)
    assert not judge_pattern("random", rng.uniform(size=(400, 9, 2)), 9, 400)
    c = (np.arange(3) + 0.5) / 3
    grid = np.stack(np.meshgrid(c, c, indexing="ij"), -1).reshape(-1, 2)[::-1]  # another order
    assert not judge_pattern("regular", np.broadcast_to(grid, (2, 9, 2)), 3, 2)


@pytest.mark.parametrize("case,test", [
    ("x equals y", aa.X_AND_Y),
    ("stratum centres passed as jitter", aa.UNIFORM),
    ("half the stratum", aa.UNIFORM),
    ("one pixel repeated", aa.SAME_PATTERN),
    ("a sample at 1.0", aa.RANGE),
    ("a stratum left empty", aa.STRATIFIED),
    ("pixels correlated", aa.BETWEEN_PIXELS),
    ("one offset shared by every stratum of a pixel", aa.WITHIN_PIXEL),
    ("one offset shared by every random sample of a pixel", aa.WITHIN_PIXEL),
])
def test_wrong_patterns_are_rejected_by_what_they_fail(case, test):
    """Each wrong pattern fails the check that measures its mistake, first: the hint follows from it (a shared
    offset leaves every sample uniform: the uniformity tests must not be the ones to fail)."""
    rng = np.random.default_rng(9)
    strata = np.stack(np.meshgrid(np.arange(4), np.arange(4)), -1).reshape(-1, 2)
    u = rng.random((400, 16, 2))
    name = "jittered"
    if case == "x equals y":
        name, pos = "random", np.repeat(u[..., :1], 2, axis=-1)
    elif case == "stratum centres passed as jitter":
        pos = np.broadcast_to((strata + 0.5) / 4, (400, 16, 2)) + rng.normal(0, 1e-3, (400, 16, 2))
    elif case == "half the stratum":
        pos = (strata + 0.5 * u) / 4
    elif case == "one pixel repeated":
        pos = np.broadcast_to((strata + u[:1]) / 4, (400, 16, 2))
    elif case == "a sample at 1.0":
        name, pos = "random", u.copy()
        pos[3, 2, 0] = 1.0
    elif case == "a stratum left empty":
        pos = (strata + u) / 4
        pos[7, 0] = pos[7, 1]
    elif case == "pixels correlated":  # 100 patterns shared by 4 pixels each: uniform overall
        pos = np.repeat((strata + u[:100]) / 4, 4, axis=0)
    elif case == "one offset shared by every stratum of a pixel":
        pos = (strata + u[:, :1]) / 4
    else:
        name, pos = "random", np.broadcast_to(u[:, :1], u.shape)
    if case != "a sample at 1.0":
        pos = np.clip(pos, 0, 0.999999)
    verdict = judge_pattern(name, pos, 4 if name == "jittered" else 16, 400)
    assert verdict.test == test, verdict.message
    assert test in verdict.message
