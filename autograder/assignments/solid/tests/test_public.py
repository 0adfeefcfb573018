"""07_solid, public tests: object_point on identity, translated, rotated, scaled and general model matrices;
turbulence on whole and fractional octave counts, far points and lattice points, with every octave kept or some
or all clamped away (replaced by the mean of |noise|); octave_limit (frequency clamping)
on footprints from 1e-5 to 10 units, at powers of two and with zero derivatives; marble and wood with and without
turbulence; sample_volume on a 4×5×3 volume and on 1×1×N and N×1×1 ones, both wraps, texel edges one ulp either side;
then renders: a marble cube, a wood sphere, a cube cut from a volume, and the same cube moved with its camera (the
pattern must move with it). A failure names the mistake the output matches (the oracle's `mistakes`)."""

import numpy as np
import pytest

from autograder.assignments.solid import checks
from autograder.rules import CONTINUOUS, DISCONTINUOUS


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_object_point(probe, expect):
    """object_point: M⁻¹ (x, y, z, 1) for identity, translations, rotations, scales and all of them"""
    checks.check_object_point(probe, expect, *checks.model_inputs())


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_turbulence(probe, expect):
    """turbulence: whole and fractional octaves, none, far points, lattice points; all kept, some or all clamped"""
    checks.check_turbulence(probe, expect, *checks.turbulence_inputs())


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_octave_limit(probe, expect):
    """octave_limit: clamp(−log2 w, 0, octaves) on footprints from 1e-5 to 10, powers of two, zero derivatives"""
    checks.check_limit(probe, expect, *checks.limit_inputs())


@pytest.mark.points(2)
@pytest.mark.partial_credit
@pytest.mark.parametrize("hook", ["marble", "wood"])
def test_procedure(hook, probe, expect):
    """marble and wood, with and without turbulence, whole and fractional octaves"""
    checks.check_procedure(probe, expect, hook, *checks.procedure_inputs())


VOLUMES = {"4x5x3": (4, 5, 3), "1x1x6": (1, 1, 6), "6x1x1": (6, 1, 1)}


@pytest.mark.points(2)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
@pytest.mark.parametrize("size", list(VOLUMES))
def test_sample_volume(size, wrap, probe, expect):
    """sample_volume (W×H×D): inside and outside [0, 1]³, texel edges and centres one ulp either side"""
    w, h, d = VOLUMES[size]
    p = checks.volume_points(w, h, d)
    mode = checks.MODES[wrap]
    checks.check_volume(probe, expect, checks.volume(w, h, d, seed=w + 3 * h + 7 * d), p, mode,
                        classes=checks.volume_classes(p, np.full(len(p), mode)))


@pytest.mark.points(1)
@pytest.mark.parametrize("scene,rule", [("marble_cube", CONTINUOUS), ("volume_cube", CONTINUOUS),
                                        ("wood_sphere", DISCONTINUOUS)], ids=["marble_cube", "volume_cube", "wood_sphere"])
def test_render(scene, rule, render, compare_images):
    """render: a marble cube, a cube cut from a volume, a wood sphere (ring edges: either side is legal)"""
    compare_images(scene, render(scene), rule)


@pytest.mark.points(2)
def test_pattern_moves_with_the_object(render, compare_images):
    """render: the same cube turned and moved, seen from a camera moved with it, looks the same"""
    still = render("object_a")
    compare_images("object_a", still, CONTINUOUS)
    checks.check_moved(still, render("object_b"))
