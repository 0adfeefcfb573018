"""04_bump, public tests: bump_normal probed alone against the float64 oracle on frames of every kind (orthonormal,
scaled as a sphere's, sheared, left-handed, N off P_u × P_v, steep slopes, tiny and huge), displace, the numpy hook
height_gradients on smooth, noisy, odd, 1×N, N×1 and 1×1 images in both wrap modes, then renders of the bumped
sphere (precomputed derivatives), the bumped plane (on the fly) and the bump beside the displacement. A failure
names the mistake the output matches (the oracle's mistakes)."""

import numpy as np
import pytest

from autograder.assignments.bump import checks
from autograder import oracles
from autograder.rules import CONTINUOUS, SHADOWED

oracle = oracles.load("bump")
INPUTS, CLASSES = oracle.bump_inputs(seed=40)


@pytest.mark.points(4)
@pytest.mark.partial_credit
def test_bump_normal(probe, expect):
    """bump_normal on 640 frames: zero gradients, orthonormal, scaled, sheared, left-handed, N off P_u × P_v, steep,
    tiny and huge frames, 1e-15 to 1e15"""
    checks.check_bump_normal(probe, expect, INPUTS, CLASSES)


@pytest.mark.points(1)
def test_bump_normal_flat(probe, expect):
    """bump_normal with zero slopes gives N back, on every kind of frame"""
    flat = {k: v.copy() for k, v in INPUTS.items()}
    flat["d_u"][:] = 0.0
    flat["d_v"][:] = 0.0
    checks.check_bump_normal(probe, expect, flat, CLASSES)


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_displace(probe, expect):
    """displace on a sphere, a plane and far from the origin, heights of both signs"""
    inputs, classes = oracle.displace_inputs(seed=41)
    checks.check_displace(probe, expect, inputs, classes)


IMAGES = oracle.height_images(seed=42)


@pytest.mark.points(1)
@pytest.mark.partial_credit
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
@pytest.mark.parametrize("name", [name for name, _ in IMAGES])
def test_height_gradients(name, wrap, call, expect):
    """height_gradients: central differences, the texel spacing, the scale and the border by the wrap mode"""
    height = dict(IMAGES)[name]
    checks.check_height_gradients(call, expect, name, height, 0.25, wrap)


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["sphere_precomputed", "plane_on_the_fly"])
def test_render_bump(scene, render, compare_images):
    """render: round bumps on a sphere (your height_gradients) and bricks' mortar on a plane (on the fly)"""
    compare_images(scene, render(scene), CONTINUOUS)


@pytest.mark.points(2)
def test_render_bump_and_displacement(render, compare_images):
    """render: the bump map beside the displacement, with the light's shadow map"""
    compare_images("bump_vs_displacement", render("bump_vs_displacement"), SHADOWED)
