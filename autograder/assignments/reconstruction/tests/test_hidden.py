"""02_reconstruction, hidden tests (not shipped): other texture sizes, far coordinates, Hermite clamped."""

import numpy as np
import pytest

from autograder import oracles
from autograder.assignments.reconstruction import grids
from autograder.rules import CONTINUOUS

oracle = oracles.load("reconstruction")
pytestmark = pytest.mark.hidden


@pytest.mark.points(1)
@pytest.mark.parametrize("hook", ["sample_nearest", "sample_bilinear", "sample_hermite"])
def test_odd_texture_far(hook, probe, expect):
    """a 3×7 texture, st up to ±20"""
    tex = grids.texture(3, 7, seed=5)
    st = np.concatenate([grids.sample_points(3, 7, extent=20.0, seed=9), grids.sample_edges(3, 7)])
    mode = (np.arange(len(st)) % 2).astype(np.float32)  # both modes, alternating
    exp = getattr(oracle, "expect_" + hook)(tex, st, mode.astype(int))
    expect(hook, exp, probe(hook, st, mode, texture=tex), {"st": st, "wrap": mode},
           default_hint="wrap every texel index with the scene's mode; texel centres at half integers for the "
                        "blends, the texel containing st·n for nearest")


@pytest.mark.points(1)
def test_render_hermite_clamp(render, compare_images):
    """render: Hermite, clamped"""
    compare_images("hermite_clamp", render("hermite_clamp"), CONTINUOUS)
