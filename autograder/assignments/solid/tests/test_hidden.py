"""07_solid, hidden tests (not shipped): other seeds and farther points, more octaves, a 1×1×1 and a larger volume,
a clamped volume of slices, the grazing turbulence plane (frequency clamping in the render) and the teapot."""

import pytest

from autograder.assignments.solid import checks
from autograder.rules import CONTINUOUS

pytestmark = pytest.mark.hidden


@pytest.mark.points(1)
def test_turbulence_far(probe, expect):
    """turbulence: another seed, points to ±40, up to 8 octaves"""
    checks.check_turbulence(probe, expect, *checks.turbulence_inputs(seed=11, extent=40.0)[:2])


@pytest.mark.points(1)
def test_octave_limit_other(probe, expect):
    """octave_limit: another seed"""
    checks.check_limit(probe, expect, *checks.limit_inputs(seed=13)[:3])


@pytest.mark.points(1)
@pytest.mark.parametrize("hook", ["marble", "wood"])
def test_procedure_other(hook, probe, expect):
    """marble and wood: another seed"""
    checks.check_procedure(probe, expect, hook, *checks.procedure_inputs(seed=17)[:2])


@pytest.mark.points(1)
@pytest.mark.parametrize("size", [(1, 1, 1), (7, 3, 9)], ids=["1x1x1", "7x3x9"])
def test_sample_volume_other(size, probe, expect):
    """sample_volume: 1×1×1 and 7×3×9, both wraps alternating"""
    p = checks.volume_points(*size, seed=19)
    for wrap in (0, 1):
        checks.check_volume(probe, expect, checks.volume(*size, seed=23), p, wrap)


@pytest.mark.points(1)
@pytest.mark.parametrize("scene", ["turbulence_plane", "volume_slices_clamp", "marble_teapot", "marble_cube_supersample"])
def test_render_hidden(scene, render, compare_images):
    """render: the grazing turbulence plane (clamped octaves), a clamped volume of slices, a marble teapot, the marble
    cube supersampled (2², 16 octaves)"""
    compare_images(scene, render(scene), CONTINUOUS)

