"""03_prefiltering, hidden tests (not shipped): other footprints, sizes and biases, pyramids clamped short of
1×1, non-square textures for the samplers, larger odd pyramids, the SAT on signed and larger tables."""

import numpy as np
import pytest

from autograder.assignments.prefiltering import grids
from autograder.assignments.prefiltering import checks
from autograder import oracles

oracle = oracles.load("prefiltering")

pytestmark = pytest.mark.hidden


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_mip_level_other_footprints(probe, expect):
    """mip_level on other footprints, large biases, max_level short of the last level"""
    dx, dy, size, _, max_level = oracle.level_probes(seed=7)
    n = len(dx)
    rng = np.random.default_rng(8)
    bias = np.where(rng.random(n) < 0.5, rng.uniform(-4, 4, n), 0.0)
    max_level = np.where(rng.random(n) < 0.3, np.minimum(max_level, 3.0), max_level)
    checks.check_level(probe, expect, dx, dy, size, bias, max_level)


@pytest.mark.points(1)
@pytest.mark.partial_credit
@pytest.mark.parametrize("name", ["sample_mip_nearest", "sample_trilinear"])
def test_mip_samplers_non_square(name, probe, expect):
    """the mip samplers on an 8×64 texture, st in [−4, 5], both wrap modes mixed"""
    st, lam = grids.mip_sampler_points(8, 64, n=500, extent=4.0, lam_range=(-2.0, 8.0), seed=33)
    wrap = (np.arange(len(st)) % 2).astype(np.float32)
    checks.check_sampler(probe, expect, name, grids.image(8, 64, seed=13), st, lam, wrap, tol=2e-4)


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_sample_rip_tall(probe, expect):
    """sample_rip on a 16×64 texture"""
    st, dx, dy = grids.rip_footprints(16, 64, n=400, seed=17)
    checks.check_rip(probe, expect, grids.image(16, 64, seed=6), st, dx, dy, 0)


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_seamless_gradients_far_and_fine(probe, expect):
    """seamless_gradients with u up to 40 turns from 0 and steps from 1e-4 to 0.22 of a turn"""
    checks.check_seamless_gradients(probe, expect, oracle.seam_quads(512, seed=22, turns=40, steps=(1e-4, 0.22)))


@pytest.mark.points(1)
@pytest.mark.parametrize("w,h", [(37, 23), (2, 1), (1, 1), (64, 3)])
def test_build_mip_pyramid_more_sizes(w, h, call):
    """build_mip_pyramid on 37×23, 2×1, 1×1 and 64×3"""
    checks.check_pyramid(call, grids.image(w, h, seed=w * 131 + h))


@pytest.mark.points(1)
def test_build_mip_pyramid_linear_average(call):
    """build_mip_pyramid on black and white stripes: level 1 is 0.5 grey (linear), not sRGB's 0.21"""
    img = np.zeros((8, 8, 4), np.float32)
    img[:, ::2, :3] = 1.0
    img[..., 3] = 1.0
    checks.check_pyramid(call, img)


@pytest.mark.points(1)
def test_build_rip_map_wide(call):
    """build_rip_map on 16×3"""
    checks.check_rip_map(call, grids.image(16, 3, seed=19))


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_sat_box_signed_odd_table(probe, expect):
    """sat_box on a 37×23 table of values in [−1, 1] (negative sums: two's complement)"""
    img = grids.image(37, 23, seed=23) * 2 - 1
    lo, hi = checks.sat_boxes(37, 23, n=800, seed=24)
    checks.check_sat_box(probe, expect, img, lo, hi)


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_sample_sat_mixed_wrap(probe, expect):
    """sample_sat on a 16×56 texture, both wrap modes mixed"""
    st, dx, dy = checks.sat_footprints(16, 56, n=800, seed=25)
    wrap = (np.arange(len(st)) % 2).astype(np.float32)
    checks.check_sample_sat(probe, expect, grids.image(16, 56, seed=26), st, dx, dy, wrap)


@pytest.mark.points(2)
def test_build_sat_large_ramp(call):
    """build_sat on 512×512: a ramp plus fine noise, every texel read back from the table to 1e-4 (a float32 table
    loses the texels far from the origin)"""
    y, x = np.mgrid[0:512, 0:512] / 512.0
    rng = np.random.default_rng(27)
    img = np.repeat(((0.6 * x + 0.3 * y)[..., None]), 4, axis=2) + rng.uniform(0, 0.05, (512, 512, 4))
    checks.check_build_sat(call, img.astype(np.float32), tol=1e-4)


@pytest.mark.points(1)
def test_render_mip_debug_nearest(render, compare_images):
    """render: the level colours through sample_mip_nearest"""
    from autograder.rules import NEAREST_LEVEL_COLOURS

    compare_images("mip_debug_nearest", render("mip_debug_nearest"), NEAREST_LEVEL_COLOURS)


@pytest.mark.points(1)
def test_render_sat_clamp(render, compare_images):
    """render: the grazing plane through the SAT with wrap = clamp (sample_sat's own path: the box kept inside)"""
    from autograder.rules import PREFILTERED

    compare_images("sat_plane_clamp", render("sat_plane_clamp"), PREFILTERED)
