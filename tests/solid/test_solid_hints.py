"""A test per hint, without GL: for every known mistake of every 07_solid hook, an output that follows that wrong
formula on the public tests' inputs is rejected and the judge names that mistake first, not another one; the right
value matches none of them."""

from __future__ import annotations

import numpy as np
import pytest

from autograder.assignments.solid import checks as inputs
from autograder.expect import judge
from autograder.assignments.solid import oracle
from framework.oracles.expect import Expectation


def _turbulence():
    p, ok, _ = inputs.turbulence_inputs()
    return oracle.expect_turbulence(p, ok[:, 0], ok[:, 1])


def _procedure(name):
    p, params, _ = inputs.procedure_inputs()
    return getattr(oracle, f"expect_{name}")(p, *params.T)


def _volume():
    w, h, d = 4, 5, 3
    p = inputs.volume_points(w, h, d)
    vol = inputs.volume(w, h, d, seed=w + 3 * h + 7 * d)
    exps = [oracle.expect_sample_volume(vol, p, wrap) for wrap in (0, 1)]
    return exps[0], exps[1]


CASES = {
    "object_point": lambda: oracle.expect_object_point(*inputs.model_inputs()[:2]),
    "turbulence": _turbulence,
    "octave_limit": lambda: oracle.expect_octave_limit(*inputs.limit_inputs()[:3]),
    "marble": lambda: _procedure("marble"),
    "wood": lambda: _procedure("wood"),
    "sample_volume (repeat)": lambda: _volume()[0],
    "sample_volume (clamp)": lambda: _volume()[1],
}


def following(exp: Expectation, k: int) -> np.ndarray:
    """An output that follows mistake k where it is compared and is right elsewhere."""
    m = exp.mistakes[k]
    return np.where(np.isneginf(m.low) & np.isposinf(m.high), exp.value, m.value)


@pytest.mark.parametrize("hook", sorted(CASES))
def test_each_mistake_is_caught_and_named_first(hook):
    exp = CASES[hook]()
    assert exp.mistakes
    problems = []
    for k, m in enumerate(exp.mistakes):
        got = following(exp, k)
        v = judge(hook, exp, got, np.zeros(len(got), bool), {"row": np.arange(len(got))})
        if v.passed:
            problems.append(f"not caught by these inputs: {m.hint}")
        elif not v.diagnosis or v.diagnosis[0] != m.hint:
            problems.append(f"{m.hint!r} named as {v.diagnosis[:1]}")
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("hook", sorted(CASES))
def test_the_right_value_matches_no_mistake(hook):
    exp = CASES[hook]()
    v = judge(hook, exp, exp.value, np.zeros(len(exp.value), bool), {"row": np.arange(len(exp.value))})
    assert v.passed and v.diagnosis == ()
