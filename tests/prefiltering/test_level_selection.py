"""mip_level on the GL device: inside GL's legal bounds (dEQP's log2(max(m_u, m_v)) … log2(m_u + m_v)) on every
probe, including zero, tiny, huge, infinite and NaN derivatives and magnification; never NaN; clamped."""

from __future__ import annotations

import numpy as np
import pytest

from framework.hookspec import HOOKS
from autograder.assignments.prefiltering import oracle

import prefilter_checks as checks  # beside this file
from framework.oracles.expect import accepts

pytestmark = pytest.mark.gl


def run_mip_level(prober, hook_file, dx, dy, size, bias, max_level):
    spec = HOOKS["mip_level"]
    a0 = np.hstack([dx, dy]).astype(np.float32)
    a1 = np.column_stack([size, bias, max_level]).astype(np.float32)
    return prober.run(hook_file, spec.call, [a0, a1])


def test_mip_level_inside_gl_bounds(prober, glsl):
    assert checks.check_mip_level(prober, glsl) == ""


def test_special_derivatives_give_finite_clamped_levels(prober, glsl):
    dx = np.array([[0, 0], [1e-30, 0], [np.inf, 0], [np.nan, 0], [0, 0], [1e20, 1e20], [1 / 1024, 0]], np.float64)
    dy = np.array([[0, 0], [0, 0], [0, 0], [0, 0], [np.nan, np.inf], [0, 0], [0, 1 / 1024]], np.float64)
    n = len(dx)
    got = run_mip_level(prober, glsl, dx, dy, np.full((n, 2), 256.0), np.zeros(n), np.full(n, 8.0)).values[:, 0]
    assert np.isfinite(got).all()
    np.testing.assert_array_equal(got, [0, 0, 8, 8, 8, 8, 0])  # zero, tiny → 0; inf, NaN, huge → the last level


def test_oracle_lambda_is_inside_its_own_bounds():
    dx, dy, size, bias, max_level = oracle.level_probes(1)
    exp = oracle.mip_lambda_expectation(dx, dy, size, bias, max_level)
    assert accepts(exp, exp.value).all()
