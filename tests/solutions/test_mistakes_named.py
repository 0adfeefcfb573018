"""A test per hint, without GL: for every known mistake of every 01/02 hook, an output that follows that wrong
formula is rejected on the public tests' targeted inputs alone (their random rows left out: a mistake must not
be caught by chance) and the judge names that mistake first, not another one."""

from __future__ import annotations

import numpy as np
import pytest

from autograder import grids
from autograder.expect import judge
from framework.oracles import mapping, reconstruction
from framework.oracles.expect import Expectation

TEX = grids.texture(5, 4)
ST = grids.sample_edges(5, 4)  # sample_points' last rows are random
ST2, MODE2 = np.concatenate([ST, ST]), np.repeat([0, 1], len(ST))
CIRCLE = np.concatenate([grids.circle(radii=(1.0, 2.5)), grids.signed_zeros(), grids.around_seam_and_axes(),
                         grids.seam(), grids.axis()])
SPHERE = np.concatenate([grids.sphere(radii=(1.0, 2.0)), grids.signed_zeros(), grids.around_seam_and_axes()])
TILES = grids.tile_edges()  # tiling() is half random
WRAPS = [np.concatenate(a) for a in zip(grids.wrap_indices(), grids.wrap_cases())]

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
