"""A test per hint, without GL: for every known mistake of every 01/02 hook, an output that follows that wrong
formula is rejected on the public tests' targeted inputs alone (their random rows left out: a mistake must not
be caught by chance) and the judge names that mistake first, not another one; made on part of its inputs, it is
named or the hint is neutral, never another mistake; mistakes the judge does not know get a neutral hint."""

from __future__ import annotations

import numpy as np
import pytest

from autograder import grids
from autograder.assignments.mapping import grids as mapping_grids
from autograder.assignments.reconstruction import grids as reconstruction_grids
from autograder.expect import judge
from autograder.assignments.mapping import oracle as mapping
from autograder.assignments.reconstruction import oracle as reconstruction
from framework.oracles.expect import Expectation

TEX = grids.texture(5, 4)
ST = reconstruction_grids.sample_edges(5, 4)  # sample_points' last rows are random
ST2, MODE2 = np.concatenate([ST, ST]), np.repeat([0, 1], len(ST))
CIRCLE = np.concatenate([grids.circle(radii=(1.0, 2.5)), grids.signed_zeros(), mapping_grids.around_seam_and_axes(),
                         mapping_grids.seam(), mapping_grids.axis()])
SPHERE = np.concatenate([grids.sphere(radii=(1.0, 2.0)), grids.signed_zeros(), mapping_grids.around_seam_and_axes()])
TILES = mapping_grids.tile_edges()  # tiling() is half random
WRAPS = [np.concatenate(a) for a in zip(reconstruction_grids.wrap_indices(), reconstruction_grids.wrap_cases())]

CASES = {
    "cylinder_uv": lambda: mapping.expect_cylinder_uv(CIRCLE),
    "cylinder_uv_atan": lambda: mapping.expect_cylinder_uv_atan(CIRCLE),
    "sphere_uv": lambda: mapping.expect_sphere_uv(SPHERE),
    "planar_uv": lambda: mapping.expect_planar_uv(np.concatenate([grids.square(extent=1.5), grids.signed_zeros()])),
    "tile_index": lambda: mapping.expect_tile_index(*TILES),
    "wrap_texel": lambda: reconstruction.expect_wrap_texel(*WRAPS),
    "sample_nearest": lambda: reconstruction.expect_sample_nearest(TEX, ST2, MODE2),
    "sample_bilinear": lambda: reconstruction.expect_sample_bilinear(TEX, ST2, MODE2),
    "sample_hermite": lambda: reconstruction.expect_sample_hermite(TEX, ST2, MODE2),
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


@pytest.mark.parametrize("hook", sorted(CASES))
def test_a_mistake_made_on_part_of_its_inputs_names_no_other(hook):
    """Each mistake followed on every other row where it shows (right elsewhere): the judge names that mistake or
    none (neutral), never another one."""
    exp = CASES[hook]()
    problems = []
    for k, m in enumerate(exp.mistakes):
        got = following(exp, k)
        half = np.arange(len(got)) % 2 == 0
        got = np.where(half[:, None], got, exp.value)
        v = judge(hook, exp, got, np.zeros(len(got), bool), {"row": np.arange(len(got))})
        if set(v.diagnosis) - {m.hint}:
            problems.append(f"{m.hint!r} half made, named {v.diagnosis}")
    assert not problems, "\n".join(problems)


def _neutral(hook: str, exp: Expectation, got: np.ndarray, says: str = "no known mistake explains") -> None:
    v = judge(hook, exp, got, np.zeros(len(got), bool), {"row": np.arange(len(got))})
    assert not v.passed and v.diagnosis == () and says in v.message, v.message


def test_mistakes_the_judge_does_not_know_get_a_neutral_hint():
    """The issue's cases: a half-turn shift is not "atan(y/x) covers half the circle", a texel off by one is not
    "int() truncates", a NaN where any u is right is not "the y < 0 branch is missing"."""
    atan = CASES["cylinder_uv_atan"]()
    _neutral("cylinder_uv_atan", atan, np.stack([np.mod(atan.value[:, 0] + 0.5, 1.0), atan.value[:, 1]], 1))
    nearest = CASES["sample_nearest"]()
    shifted = reconstruction.expect_sample_nearest(TEX, ST2 + 1.0 / np.array([5.0, 4.0]), MODE2).value
    _neutral("sample_nearest", nearest, shifted)
    cylinder = CASES["cylinder_uv"]()
    axis = cylinder.free[:, 0]
    assert axis.any()
    _neutral("cylinder_uv", cylinder, np.where(axis[:, None] & [True, False], np.nan, cylinder.value),
             says="not NaN or ±inf")
