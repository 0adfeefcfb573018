"""01_mapping, hidden tests (not shipped): far from the unit shapes, near the poles, huge coordinates."""

import numpy as np
import pytest

from autograder import oracles
from autograder.assignments.mapping import grids
from autograder.rules import SEAM

oracle = oracles.load("mapping")
pytestmark = pytest.mark.hidden


@pytest.mark.points(1)
def test_cylinder_uv_large(probe, expect):
    """cylinder_uv far out: radius 1e3 and 1e-3"""
    p = grids.circle(n=32, radii=(1e3, 1e-3), zs=(-1.0, 0.5))
    expect("cylinder_uv", oracle.expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p},
           default_hint="normalise by r = √(x² + y²): u depends on the direction of (x, y), not its length")


@pytest.mark.points(1)
def test_sphere_uv_near_poles(probe, expect):
    """sphere_uv just off the poles (float32 acos loses precision there)"""
    p = np.concatenate([grids.near_poles(), grids.sphere(n=8, rings=3, radii=(5.0,))])
    expect("sphere_uv", oracle.expect_sphere_uv(p), probe("sphere_uv", p), {"p": p},
           default_hint="near the poles use θ = atan(√(x² + y²), z), stable where acos is not")


@pytest.mark.points(1)
def test_tile_index_large(probe, expect):
    """tile_index at large and negative coordinates, |u·s·n| up to 2²⁴ (the end of its exact range)"""
    rng = np.random.default_rng(11)
    uv = rng.uniform(-300, 300, size=(128, 2)).astype(np.float32)
    s = np.tile(np.float32([1.0, 2.0]), (128, 1))
    n = np.tile(np.float32([6, 5]), (128, 1))  # not powers of two: an unsigned % is wrong too
    uv, s, n = (np.concatenate(a) for a in zip((uv, s, n), grids.tile_top()))
    expect("tile_index", oracle.expect_tile_index(uv, s, n), probe("tile_index", uv, s, n),
           {"uv": uv, "s": s, "n": n}, default_hint="i = ⌊(u·s·n_x) mod n_x⌋ with a positive modulo")


@pytest.mark.points(1)
def test_render_cylinder_atan(render, compare_images):
    """render: the cylinder through cylinder_uv_atan"""
    compare_images("cylinder_atan", render("cylinder_atan"), SEAM)
