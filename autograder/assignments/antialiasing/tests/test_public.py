"""06_antialiasing, public tests: the sample patterns (the shape, [0, 1)², one sample per stratum, the grid's
centres; uniformity and independence by Kolmogorov–Smirnov and χ² at a fixed significance on fixed seeds: any
correct pattern passes, not only the solution's stream), the four filters (inside, beyond and one ulp either side
of the support's edge), the resolve on sample stores the tests build (borders, missing samples, HDR spikes under
Lanczos's negative lobes), the adaptive decision (edges along x, along y, both, none, at the maximum level), then
renders of the checker plane."""

import pytest

from autograder.assignments.antialiasing import checks

# --- the patterns ------------------------------------------------------------------------------------------------


@pytest.mark.points(1)
@pytest.mark.parametrize("n", [1, 2, 4, 5, 16])
def test_regular_pattern(n, call):
    """regular_pattern: the n×n stratum centres in every pixel"""
    checks.check_pattern(call, "regular", n, pixels=3, seed=0)


@pytest.mark.points(2)
@pytest.mark.parametrize("n", [2, 4, 16])
def test_jittered_pattern(n, call):
    """jittered_pattern on 400 pixels: one sample per stratum, uniform inside it (KS, χ²), independent between
    pixels (a contingency χ², sample by sample), at significance 1e-4 each"""
    checks.check_pattern(call, "jittered", n, pixels=400, seed=11)


@pytest.mark.points(2)
@pytest.mark.parametrize("count", [1, 16, 256])
def test_random_pattern(count, call):
    """random_pattern on 400 pixels: uniform over the pixel (KS, χ²), independent between pixels"""
    checks.check_pattern(call, "random", count, pixels=400, seed=12)


@pytest.mark.points(1)
@pytest.mark.parametrize("name", ["jittered", "random"])
def test_pattern_seeded(name, call):
    """the same seed gives the same pattern, another seed another one"""
    checks.check_reproducible(call, name, 4 if name == "jittered" else 16, seed=5)


# --- the filters and the resolve ------------------------------------------------------------------------------------


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_filter_weight(probe, expect):
    """filter_weight: box, tent, Gaussian and Lanczos at radii 1/16 to 4 (the scene's limit), inside, beyond and at
    the support's edge (the box's edge exactly: inside)"""
    checks.check_weights(probe, expect, checks.weight_inputs(seed=1, radii=(0.0625, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5,
                                                                             4.0)))


COMBOS = [(0.5, 0), (1.0, 0), (1.0, 1), (1.5, 1), (1.5, 2), (2.0, 3), (1.0, 3), (1.5, 0), (4.0, 1), (4.0, 0)]
# (radius, filter): up to 4 (the scene's limit, a reach of 4 pixels); the box at 1.5 with a sample on its edge


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_resolve_pixel(probe, expect):
    """resolve_pixel on a 9×7 store of 16 jittered samples a pixel: every pixel, borders included, each filter"""
    colours, grids, positions = checks.resolve_samples(9, 7, 16, seed=2)
    checks.check_resolve(probe, expect, colours, grids, positions, checks.resolve_rows(9, 7, COMBOS))


@pytest.mark.points(3)
@pytest.mark.partial_credit
@pytest.mark.parametrize("level,max_levels", [(1, (1, 2, 4)), (2, (2, 3))])
def test_adaptive_level(level, max_levels, probe, expect):
    """adaptive_level on 2×2 and 4×4 grids: edges between horizontal neighbours, vertical ones, both, none, and the
    maximum level"""
    colours = checks.adaptive_samples(12, 10, level, seed=3 + level)
    checks.check_adaptive(probe, expect, colours, checks.adaptive_rows(12, 10, level, max_levels=max_levels))


@pytest.mark.points(1)
@pytest.mark.partial_credit
@pytest.mark.parametrize("level", [1, 2])
def test_adaptive_level_ties(level, probe, expect):
    """adaptive_level where a difference equals the threshold exactly (no subdivision: more than threshold) and where
    one channel alone differs"""
    colours = checks.adaptive_tie_samples(8, 6, level, seed=30 + level)
    checks.check_adaptive(probe, expect, colours, checks.adaptive_rows(8, 6, level, thresholds=(0.25, 0.125),
                                                                        max_levels=(level + 1,)), margin=0.0)


# --- renders ------------------------------------------------------------------------------------------------------


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["regular_tent", "adaptive_box"])
def test_render(scene, render, compare_images):
    """render: the checker plane to the horizon, 4×4 regular samples under a tent, and adaptive (levels 1 to 2)"""
    compare_images(scene, render(scene), checks.RENDER)
