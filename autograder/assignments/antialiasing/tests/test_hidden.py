"""06_antialiasing, hidden tests (not shipped): other sizes, seeds and counts of the patterns, other radii and
stores for the filters and the resolve, level 3 for the adaptive decision, a jittered render."""

import pytest

from autograder.assignments.antialiasing import checks

pytestmark = pytest.mark.hidden


@pytest.mark.points(1)
@pytest.mark.parametrize("n", [3, 8])
def test_regular_pattern_more(n, call):
    """regular_pattern, 3×3 and 8×8"""
    checks.check_pattern(call, "regular", n, pixels=2, seed=3)


@pytest.mark.points(1)
@pytest.mark.parametrize("n", [3, 8])
def test_jittered_pattern_more(n, call):
    """jittered_pattern, 3×3 on 600 pixels and 8×8 on 400, other seeds"""
    checks.check_pattern(call, "jittered", n, pixels=600 if n == 3 else 400, seed=41 + n)


@pytest.mark.points(1)
def test_random_pattern_more(call):
    """random_pattern, 7 samples on 500 pixels"""
    checks.check_pattern(call, "random", 7, pixels=500, seed=43)


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_filter_weight_more(probe, expect):
    """filter_weight at radii 0.6, 1.25, 1.8, 3.5"""
    checks.check_weights(probe, expect, checks.weight_inputs(seed=7, n=800, radii=(0.6, 1.25, 1.8, 3.5)))


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_resolve_pixel_more(probe, expect):
    """resolve_pixel on a 6×11 store of 9 samples a pixel, radii 0.75 to 2.5"""
    colours, grids, positions = checks.resolve_samples(6, 11, 9, seed=8, missing=0.4)
    combos = [(0.75, 0), (2.5, 1), (2.5, 2), (1.5, 3), (2.5, 3)]
    checks.check_resolve(probe, expect, colours, grids, positions, checks.resolve_rows(6, 11, combos))


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_adaptive_level_more(probe, expect):
    """adaptive_level on 8×8 grids (level 3), thresholds 0.1 and 0.3"""
    colours = checks.adaptive_samples(8, 6, 3, seed=9)
    checks.check_adaptive(probe, expect, colours, checks.adaptive_rows(8, 6, 3, thresholds=(0.1, 0.3),
                                                                        max_levels=(3, 4)))


@pytest.mark.points(1)
def test_render_jittered(render, compare_images):
    """render: 4×4 jittered samples under a Gaussian (your stream: a statistical allowance)"""
    compare_images("jittered_gaussian", render("jittered_gaussian"), checks.JITTERED_RENDER)


@pytest.mark.points(1)
def test_render_lanczos(render, compare_images):
    """render: the checker plane, 2×2 regular samples under Lanczos of radius 2 (its negative lobes)"""
    compare_images("regular_lanczos", render("regular_lanczos"), checks.RENDER)
