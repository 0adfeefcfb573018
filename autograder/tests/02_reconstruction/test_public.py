"""02_reconstruction, public tests: wrap, nearest, bilinear and Hermite probed on a small float texture,
then magnified renders of a checkerboard."""

import numpy as np
import pytest

from autograder import grids, oracles
from autograder.rules import CONTINUOUS, DISCONTINUOUS

oracle = oracles.load("reconstruction")

W, H = 5, 4
TEX = grids.texture(W, H)
ST = grids.sample_points(W, H)
HALF = "texel centres are at half integers: i0 = ⌊u − ½⌋, α = frac(u − ½) (GL's bilinear, not the slides' corner)"
WRAP_HINT = "coordinates outside [0, 1] go through wrap_texel with the scene's mode"


def outside(st):
    return ((st < 0) | (st > 1)).any(axis=1)


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_wrap_texel(probe, expect):
    """wrap_texel: repeat and clamp, negative indices"""
    i, n, mode = grids.wrap_indices()
    hints = [((mode == 0) & (i < 0).any(axis=1), "repeat: a positive modulo, −1 → n − 1 "
                                                 "(the integer % is undefined for negative operands)"),
             (mode == 1, "clamp: i clamped to [0, n − 1]"), (mode == 0, "repeat: i mod n")]
    expect("wrap_texel", oracle.expect_wrap_texel(i, n, mode), probe("wrap_texel", i, n, mode),
           {"i": i, "n": n, "mode": mode}, hints=hints)


@pytest.mark.points(2)
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_nearest(wrap, probe, expect):
    """sample_nearest on texel edges and outside [0, 1]"""
    mode = np.full(len(ST), {"repeat": 0, "clamp": 1}[wrap], np.float32)
    expect("sample_nearest", oracle.expect_sample_nearest(TEX, ST, wrap),
           probe("sample_nearest", ST, mode, texture=TEX), {"st": ST, "wrap": mode},
           hints=[(outside(ST), WRAP_HINT)], default_hint="the texel containing (u, v) = st·n is (⌊u⌋, ⌊v⌋)")


@pytest.mark.points(3)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_bilinear(wrap, probe, expect):
    """sample_bilinear at centres, edges, thirds, outside [0, 1]"""
    mode = np.full(len(ST), {"repeat": 0, "clamp": 1}[wrap], np.float32)
    expect("sample_bilinear", oracle.expect_sample_bilinear(TEX, ST, wrap),
           probe("sample_bilinear", ST, mode, texture=TEX), {"st": ST, "wrap": mode},
           hints=[(~outside(ST), HALF), (outside(ST), WRAP_HINT)])


@pytest.mark.points(3)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_hermite(wrap, probe, expect):
    """sample_hermite: eased weights, exact at texel centres"""
    mode = np.full(len(ST), {"repeat": 0, "clamp": 1}[wrap], np.float32)
    expect("sample_hermite", oracle.expect_sample_hermite(TEX, ST, wrap),
           probe("sample_hermite", ST, mode, texture=TEX), {"st": ST, "wrap": mode},
           hints=[(~outside(ST), "Hermite eases the bilinear weights: α'' = 3α² − 2α³ (and β''); " + HALF),
                  (outside(ST), WRAP_HINT)])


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
