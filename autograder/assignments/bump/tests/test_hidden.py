"""04_bump, hidden tests (not shipped): other frames and slopes, other height images and scales (negative heights,
a larger odd image), and renders of a left-handed frame (a cylinder's bottom cap) and the teapot's patch frames."""

import numpy as np
import pytest

from autograder.assignments.bump import checks
from autograder import oracles
from autograder.rules import CONTINUOUS

oracle = oracles.load("bump")

pytestmark = pytest.mark.hidden


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_bump_normal_other_frames(probe, expect):
    """bump_normal on another 640 frames of every kind, 1e-15 to 1e15"""
    inputs, classes = oracle.bump_inputs(seed=140)
    checks.check_bump_normal(probe, expect, inputs, classes)


@pytest.mark.points(1)
@pytest.mark.parametrize("wrap", ["repeat", "clamp"])
def test_height_gradients_dents(wrap, call, expect):
    """height_gradients on a 31×17 noise image with a negative scale (dents)"""
    rng = np.random.default_rng(43)
    checks.check_height_gradients(call, expect, "31x17 noise", rng.uniform(0, 1, (17, 31)), -0.8, wrap)


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["cylinder_caps", "teapot_ridges"])
def test_render_frames(scene, render, compare_images):
    """render: a left-handed frame (the bottom cap) and the teapot's patches"""
    compare_images(scene, render(scene), CONTINUOUS)
