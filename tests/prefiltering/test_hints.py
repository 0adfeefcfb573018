"""A test per hint, without GL: for every known mistake of every 03 GLSL hook, an output that follows that wrong
formula on the public tests' inputs is rejected and the judge names that mistake first, not another one."""

from __future__ import annotations

import numpy as np
import pytest

from autograder.assignments.prefiltering import grids
from autograder.assignments.prefiltering import checks
from autograder.expect import judge
from autograder.assignments.prefiltering import oracle
from framework.probe import MAX_WIDTH


def _levels():
    dx, dy, size, bias, max_level = oracle.level_probes()
    extra = checks._level_classes_rows()
    return oracle.mip_lambda_expectation(*(np.concatenate([a, e]) for a, e in
                                           zip((dx, dy, size, bias, max_level), extra)))


def _sampler(name):
    img = grids.image(32, 16, seed=11)
    st, lam = grids.mip_sampler_points(32, 16)
    return oracle.sampler_expectation(oracle.mip_pyramid(img), st.astype(np.float64), lam.astype(np.float64),
                                      np.arange(len(st)) % 2, name, checks.SAMPLER_TOL)


def _rip():
    st, dx, dy = (np.vstack(a) for a in zip(grids.rip_footprints(32, 16), checks._footprint_classes(32, 16, 1)))
    rip = oracle.rip_map(grids.image(32, 16, seed=4))
    return oracle.rip_expectation(rip, *(a.astype(np.float64) for a in (st, dx, dy)), 0, checks.SAMPLER_TOL)


def _sat_box():
    img = grids.image(48, 40, seed=3)
    lo, hi = checks.sat_boxes(48, 40)
    return oracle.sat_box_expectation(img, lo, hi, checks.SAT_TOL, *checks.grader_table(img))


def _sample_sat():
    st, dx, dy = (a.astype(np.float64) for a in checks.sat_footprints(48, 40))
    return oracle.sample_sat_expectation(grids.image(48, 40, seed=3), st, dx, dy, np.arange(len(st)) % 2,
                                         checks.SAT_TOL * 10)


def _seam():
    uv, _ = oracle.quad_inputs(oracle.seam_quads(512, seed=21), MAX_WIDTH)
    return oracle.seamless_gradients(uv, MAX_WIDTH)


CASES = {"mip_level": _levels, "sample_mip_nearest": lambda: _sampler("sample_mip_nearest"),
         "sample_trilinear": lambda: _sampler("sample_trilinear"), "sample_rip": _rip, "sat_box": _sat_box,
         "sample_sat": _sample_sat, "seamless_gradients": _seam}
MISTAKES = [(hook, k) for hook, make in CASES.items() for k in range(len(make().mistakes))]


@pytest.mark.parametrize("hook,k", MISTAKES, ids=[f"{h}-{k}" for h, k in MISTAKES])
def test_each_mistake_gets_its_own_hint(hook, k):
    exp = CASES[hook]()
    m = exp.mistakes[k]
    # rows where the wrong formula is undefined (a shifted box outside the table); a NaN value is a NaN output
    invalid = (np.isnan(m.low) & ~np.isnan(m.value)).any(axis=1, keepdims=True)
    got = np.where(invalid, exp.value, m.value)
    v = judge(hook, exp, got, np.zeros(len(got), bool), {})
    assert not v.passed, f"{hook}: the mistake {m.hint!r} gives the right answer on every input"
    assert v.diagnosis and v.diagnosis[0] == m.hint, f"{hook}: {m.hint!r} was named {v.diagnosis[:1]}"
