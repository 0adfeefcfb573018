"""02_reconstruction, public tests: wrap, nearest, bilinear and Hermite probed on a small float texture, on
input classes (both wrap modes, inside and outside [0, 1], one float32 ulp either side of every texel edge
and centre, signed zeros), then magnified renders of a checkerboard. A failure names the mistake the output
matches (the oracle's `mistakes`)."""

import numpy as np
import pytest

from autograder import oracles
from autograder.assignments.reconstruction import grids
from autograder.rules import CONTINUOUS, DISCONTINUOUS

oracle = oracles.load("reconstruction")

W, H = 5, 4
TEX = grids.texture(W, H)
ST = np.concatenate([grids.sample_points(W, H), grids.sample_edges(W, H)])
MODES = {"repeat": 0, "clamp": 1}
WRAP = "repeat: i mod n with a positive modulo (−1 → n − 1); clamp: i clamped to [0, n − 1]"
NEAREST = "the texel containing (u, v) = st·n is (⌊u⌋, ⌊v⌋), wrapped with the scene's mode"
BILINEAR = ("i0 = ⌊u − ½⌋, α = frac(u − ½) (texel centres at half integers), the four texels wrapped, "
            "c = (1 − α)(1 − β) c_ij + α(1 − β) c_(i+1)j + (1 − α)β c_i(j+1) + αβ c_(i+1)(j+1)")
HERMITE = "Hermite eases the bilinear weights: α'' = 3α² − 2α³ (and β''); " + BILINEAR


def both_modes(st):
    """st once per wrap mode, and the mode per row."""
    return np.concatenate([st, st]), np.repeat(np.float32([0, 1]), len(st))


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_wrap_texel(probe, expect):
    """wrap_texel: repeat and clamp, negative indices and indices past n, along each axis, to int32's ends"""
    i, n, mode = (np.concatenate(a) for a in zip(grids.wrap_indices(), grids.wrap_cases(), grids.wrap_far()))
    expect("wrap_texel", oracle.expect_wrap_texel(i, n, mode), probe("wrap_texel", i, n, mode),
           {"i": i, "n": n, "mode": mode}, default_hint=WRAP, classes=grids.wrap_classes(i, n, mode))


@pytest.mark.points(2)
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_nearest(wrap, probe, expect):
    """sample_nearest on texel edges (one ulp either side), signed zeros and outside [0, 1]"""
    mode = np.full(len(ST), MODES[wrap], np.float32)
    expect("sample_nearest", oracle.expect_sample_nearest(TEX, ST, wrap),
           probe("sample_nearest", ST, mode, texture=TEX), {"st": ST, "wrap": mode}, default_hint=NEAREST)


@pytest.mark.points(6)
@pytest.mark.partial_credit
@pytest.mark.parametrize("hook,hint", [("sample_bilinear", BILINEAR), ("sample_hermite", HERMITE)],
                         ids=["sample_bilinear", "sample_hermite"])
def test_sample_blended(hook, hint, probe, expect):
    """bilinear or Hermite, both wrap modes: centres, edges (one ulp either side), thirds, outside [0, 1]"""
    st, mode = both_modes(ST)
    exp = getattr(oracle, "expect_" + hook)(TEX, st, mode.astype(int))
    expect(hook, exp, probe(hook, st, mode, texture=TEX), {"st": st, "wrap": mode}, default_hint=hint,
           classes=grids.sample_classes(st, W, H, mode))


@pytest.mark.points(1)
@pytest.mark.parametrize("scene", ["nearest_repeat", "nearest_clamp"])
def test_render_nearest(scene, render, compare_images):
    """render: nearest, magnified"""
    compare_images(scene, render(scene), DISCONTINUOUS)


@pytest.mark.points(1)
@pytest.mark.parametrize("scene", ["bilinear_repeat", "bilinear_clamp", "hermite_repeat"])
def test_render_smooth(scene, render, compare_images):
    """render: bilinear and Hermite, magnified"""
    compare_images(scene, render(scene), CONTINUOUS)
