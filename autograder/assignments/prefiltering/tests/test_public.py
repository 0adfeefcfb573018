"""03_prefiltering, public tests: level selection against GL's legal bounds (dEQP's), the mip samplers and the
RIP lookup against the oracles, the seam's gradients (Tarini) on chosen 2×2 quads, the numpy builders (pyramid,
RIP map, summed-area table) against the oracles at float32 precision, the SAT lookups, then renders of the
grazing plane. Every probe of mip_level, sample_rip and sample_sat also holds NaN, ±inf, ±0, tiny and huge values
in each derivative component and rotated or sheared footprints, and every mip sampler probe λ and st one ulp
either side of the level and texel boundaries (autograder/assignments/prefiltering/checks.py): a hook wrong on a whole class fails
each of its tests."""

import numpy as np
import pytest

from autograder.assignments.prefiltering import grids
from autograder.assignments.prefiltering import checks
from autograder.rules import LEVEL_COLOURS, NEAREST_PLANE, PREFILTERED, TRILINEAR_PLANE
from autograder import oracles

oracle = oracles.load("prefiltering")
LEVELS = oracle.level_probes()
N_RANDOM = 2000  # level_probes: 2000 random footprints, then the special derivatives


def _rows(sel):
    dx, dy, size, bias, max_level = LEVELS
    return dx[sel], dy[sel], size[sel], bias[sel], max_level[sel]


# --- mip_level ------------------------------------------------------------------------------------------


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_mip_level_random(probe, expect):
    """mip_level on 2000 footprints, magnification to far minification, with and without bias"""
    checks.check_level(probe, expect, *_rows(slice(0, N_RANDOM)))


@pytest.mark.points(2)
def test_mip_level_special_derivatives(probe, expect):
    """mip_level with zero, tiny, huge, infinite and NaN derivatives: finite, clamped"""
    dx, dy, size, bias, max_level = _rows(slice(N_RANDOM, None))
    nan = np.isnan(dx).any(axis=1) | np.isnan(dy).any(axis=1)
    checks.check_level(probe, expect, dx, dy, size, bias, max_level,
                       hints=[(nan, "NaN derivatives give max_level: test isnan(dst_dx), isnan(dst_dy) first"),
                              (~nan, "λ clamped to [0, max_level]: log2 0 = −∞ and log2 ∞ = ∞ must be clamped")])


@pytest.mark.points(1)
def test_mip_level_exact_powers(probe, expect):
    """mip_level on axis-aligned footprints of ρ = 2^k texels: λ = k exactly"""
    checks.check_level(probe, expect, *grids.axis_aligned_levels(ks=range(0, 9)))


@pytest.mark.points(1)
def test_mip_level_magnification(probe, expect):
    """mip_level when a texel covers several pixels (ρ < 1): level 0"""
    checks.check_level(probe, expect, *grids.axis_aligned_levels(ks=range(-6, 1)),
                       default_hint="magnification: ρ ≤ 1 gives λ ≤ 0, clamped to level 0")


@pytest.mark.points(1)
def test_mip_level_bias(probe, expect):
    """mip_level with a bias from −16 to 16 (the scene's limit), and the clamp after it"""
    checks.check_level(probe, expect, *grids.axis_aligned_levels(ks=range(-2, 10), biases=(-16.0, -1.5, 0.5, 1.0,
                                                                                           16.0)))


# --- the mip samplers -------------------------------------------------------------------------------------

MIP_IMAGE = grids.image(32, 16, seed=11)
MIP_ST, MIP_LAM = grids.mip_sampler_points(32, 16)


@pytest.mark.points(2)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_mip_nearest(wrap, probe, expect):
    """sample_mip_nearest at given λ (either level where λ rounds at k + ½)"""
    checks.check_sampler(probe, expect, "sample_mip_nearest", MIP_IMAGE, MIP_ST, MIP_LAM, {"repeat": 0, "clamp": 1}[wrap])


@pytest.mark.points(3)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_trilinear(wrap, probe, expect):
    """sample_trilinear at given λ, below 0 and beyond the last level"""
    checks.check_sampler(probe, expect, "sample_trilinear", MIP_IMAGE, MIP_ST, MIP_LAM, {"repeat": 0, "clamp": 1}[wrap])


@pytest.mark.points(2)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_rip(wrap, probe, expect):
    """sample_rip: a level per axis for axis-aligned footprints"""
    st, dx, dy = grids.rip_footprints(32, 16)
    checks.check_rip(probe, expect, grids.image(32, 16, seed=4), st, dx, dy, {"repeat": 0, "clamp": 1}[wrap])


# --- the seam -----------------------------------------------------------------------------------------------


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_seamless_gradients(probe, expect):
    """seamless_gradients (Tarini): on 2×2 quads where u wraps (0.99 → 0.01) along x, along y or at a corner, or
    crosses the half turn, or neither: the small derivatives, never the jump"""
    checks.check_seamless_gradients(probe, expect, oracle.seam_quads(512, seed=21))


# --- the numpy builders -----------------------------------------------------------------------------------


@pytest.mark.points(2)
def test_build_mip_pyramid_square(call):
    """build_mip_pyramid on 16×16: every level against the oracle (float32 precision)"""
    checks.check_pyramid(call, grids.image(16, 16, seed=1))


@pytest.mark.points(1)
@pytest.mark.parametrize("w,h", [(13, 7), (6, 9), (1, 6), (1, 1), (9, 1), (3, 3)])
def test_build_mip_pyramid_odd_and_non_square(w, h, call):
    """build_mip_pyramid on odd, non-square, 1×N, N×1 and 1×1 sizes: GL's level sizes, no texel dropped"""
    checks.check_pyramid(call, grids.image(w, h, seed=w * 31 + h))


@pytest.mark.points(1)
def test_mip_pyramid_four_thirds(call):
    """the pyramid of a 32×32 image holds 4/3 of its texels (1365 = (4·1024 − 1)/3)"""
    from autograder.expect import ProbeFailure

    levels = checks.check_pyramid(call, grids.image(32, 32, seed=2))
    total = sum(int(np.prod(np.shape(lv)[:2])) for lv in levels)
    if total != 1365:
        raise ProbeFailure(f"build_mip_pyramid on 32×32: {total} texels in all ({checks.four_thirds(levels):.4f}× "
                           "the image), expected 1365 (4/3 less 1/3 of the 1×1 level)")


@pytest.mark.points(2)
@pytest.mark.parametrize("w,h", [(8, 4), (5, 3)])
def test_build_rip_map(w, h, call):
    """build_rip_map: rip[j][i] halves u i times and v j times, against the oracle"""
    checks.check_rip_map(call, grids.image(w, h, seed=w + 7 * h))


# --- the summed-area table -----------------------------------------------------------------------------------

SAT_IMAGE = grids.image(48, 40, seed=3)


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_sat_box(probe, expect):
    """sat_box: box averages from a table, random boxes and boxes on the edges"""
    lo, hi = checks.sat_boxes(48, 40)
    checks.check_sat_box(probe, expect, SAT_IMAGE, lo, hi)


@pytest.mark.points(2)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_sample_sat(wrap, probe, expect):
    """sample_sat: the footprint's rectangle, at the edges split (repeat) or cut (clamp)"""
    st, dx, dy = checks.sat_footprints(48, 40)
    checks.check_sample_sat(probe, expect, SAT_IMAGE, st, dx, dy, {"repeat": 0, "clamp": 1}[wrap])


@pytest.mark.points(2)
@pytest.mark.parametrize("w,h", [(24, 16), (7, 5)])
def test_build_sat(w, h, call):
    """build_sat: each texel read back from the table, no box sum overflowing; also on negative, signed and HDR
    images, every texel just below a power of two, 1×1, 1×N and N×1"""
    checks.check_build_sat(call, grids.image(w, h, seed=w + h))


# --- renders ------------------------------------------------------------------------------------------------


RENDERS = {"trilinear_plane": TRILINEAR_PLANE, "mip_debug_levels": LEVEL_COLOURS, "rip_plane": PREFILTERED,
           "sat_plane": PREFILTERED}


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", list(RENDERS))
def test_render_prefiltered(scene, render, compare_images):
    """render: the grazing plane, trilinear (your pyramid), the level colours, the RIP map, the SAT"""
    compare_images(scene, render(scene), RENDERS[scene])


@pytest.mark.points(1)
def test_render_mip_nearest(render, compare_images):
    """render: the grazing plane through sample_mip_nearest"""
    compare_images("mip_nearest_plane", render("mip_nearest_plane"), NEAREST_PLANE)
