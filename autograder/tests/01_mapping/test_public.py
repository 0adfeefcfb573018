"""01_mapping, public tests: each mapping probed alone on grids through its pitfalls, then whole renders."""

import numpy as np
import pytest

from autograder import grids, oracles
from autograder.rules import DISCONTINUOUS, SEAM

oracle = oracles.load("mapping")

Y_NEG = "the y < 0 branch: u = 1 − arccos(x/r)/2π there"
NORMALISE = "a forgotten normalisation: arccos(x/r) with r = √(x² + y²), not arccos(x)"
AXIS = "on the axis (r = 0) any u is right, but not NaN: guard the division by r"
V_CYL = "v = (z + 1)/2"


def cylinder_hints(p):
    r = np.hypot(p[:, 0], p[:, 1])
    return [(p[:, 1] < 0, Y_NEG), (np.abs(r - 1) > 1e-3, NORMALISE), (r == 0, AXIS)]


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_cylinder_uv_circle(probe, expect):
    """cylinder_uv around the circle, radius 1 and 2.5"""
    p = grids.circle(radii=(1.0, 2.5))
    expect("cylinder_uv", oracle.expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p},
           hints=cylinder_hints(p), default_hint=V_CYL)


@pytest.mark.points(1)
def test_cylinder_uv_seam_and_axis(probe, expect):
    """cylinder_uv at the seam (y = ±0) and on the axis"""
    p = np.concatenate([grids.seam(), grids.axis()])
    expect("cylinder_uv", oracle.expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p},
           hints=[(np.hypot(p[:, 0], p[:, 1]) == 0, AXIS)] + cylinder_hints(p), default_hint=V_CYL)


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_cylinder_uv_atan(probe, expect):
    """cylinder_uv_atan around the circle and at the seam"""
    p = np.concatenate([grids.circle(radii=(1.0, 2.5)), grids.seam()])
    expect("cylinder_uv_atan", oracle.expect_cylinder_uv_atan(p), probe("cylinder_uv_atan", p), {"p": p},
           hints=[(p[:, 1] < 0, "atan(y, x) is negative for y < 0: add one turn there, so u is in [0, 1)")],
           default_hint=V_CYL)


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_sphere_uv(probe, expect):
    """sphere_uv from pole to pole, radius 1 and 2"""
    p = grids.sphere(radii=(1.0, 2.0))
    r = np.linalg.norm(p, axis=1)
    expect("sphere_uv", oracle.expect_sphere_uv(p), probe("sphere_uv", p), {"p": p},
           hints=[(p[:, 1] < 0, Y_NEG), (np.abs(r - 1) > 1e-3, "normalise: v = arccos(z/r)/π with r = |p|")],
           default_hint="v = arccos(z/r)/π, 0 at the north pole (z = r)")


@pytest.mark.points(1)
def test_planar_uv(probe, expect):
    """planar_uv on the square and beyond it"""
    p = grids.square(extent=1.5)
    expect("planar_uv", oracle.expect_planar_uv(p), probe("planar_uv", p), {"p": p},
           default_hint="u = (x + 1)/2 from x, v = (y + 1)/2 from y")


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_tile_index(probe, expect):
    """tile_index: texel boundaries, negative coordinates"""
    uv, s, n = grids.tiling()
    x = uv * s * n
    expect("tile_index", oracle.expect_tile_index(uv, s, n), probe("tile_index", uv, s, n),
           {"uv": uv, "s": s, "n": n},
           hints=[((x < 0).any(axis=1), "a negative coordinate: the modulo must be positive (−0.5 mod 4 = 3.5); "
                                        "C's fmod and the integer % follow the sign of x")],
           default_hint="i = ⌊(u·s·n_x) mod n_x⌋")


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["cylinder", "sphere"])
def test_render_curved(scene, render, compare_images):
    """render: the UV grid on a curved surface"""
    compare_images(scene, render(scene), SEAM)


@pytest.mark.points(1)
@pytest.mark.parametrize("scene", ["planar", "tiling"])
def test_render_flat(scene, render, compare_images):
    """render: planar projection and tiling"""
    compare_images(scene, render(scene), DISCONTINUOUS)
