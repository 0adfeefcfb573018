"""01_mapping, public tests: each mapping probed alone on input classes through its pitfalls (quadrants, the
seam and the axis one float32 ulp either side, signed zeros, other radii, texel and tile edges, negatives),
then whole renders. A failure names the mistake the output matches (the oracle's `mistakes`)."""

import numpy as np
import pytest

from autograder import oracles
from autograder.assignments.mapping import grids
from autograder.rules import DISCONTINUOUS, SEAM

oracle = oracles.load("mapping")

CYLINDER = "u = arccos(x/r)/2π for y ≥ 0, 1 − arccos(x/r)/2π for y < 0, with r = √(x² + y²); v = (z + 1)/2"
ATAN = "u = atan(y, x)/2π, plus one turn where it is negative; v = (z + 1)/2"
SPHERE = "u as the cylinder's (from x and y only); v = arccos(z/r)/π with r = |p|, 0 at the north pole (z = r)"
PLANAR = "u = (x + 1)/2 from x, v = (y + 1)/2 from y"
TILE = "i = ⌊(u·s·n_x) mod n_x⌋ with a positive modulo, 0 ≤ i < n_x (and j from v)"


def around_the_circle():
    """Around the circle (radius 1 and 2.5), signed zeros, one ulp either side of the seam and the axes."""
    return np.concatenate([grids.circle(radii=(1.0, 2.5)), grids.signed_zeros(), grids.around_seam_and_axes()])


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_cylinder_uv_circle(probe, expect):
    """cylinder_uv around the circle, radius 1 and 2.5, by quadrant"""
    p = grids.circle(radii=(1.0, 2.5))
    expect("cylinder_uv", oracle.expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p},
           default_hint=CYLINDER, classes=grids.quadrants(p))


@pytest.mark.points(1)
def test_cylinder_uv_seam_and_axis(probe, expect):
    """cylinder_uv at the seam and the axes (±0, one ulp either side) and on the axis"""
    p = np.concatenate([grids.seam(), grids.axis(), grids.signed_zeros(), grids.around_seam_and_axes()])
    expect("cylinder_uv", oracle.expect_cylinder_uv(p), probe("cylinder_uv", p), {"p": p}, default_hint=CYLINDER)


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_cylinder_uv_atan(probe, expect):
    """cylinder_uv_atan around the circle, at the seam and the axes, by quadrant"""
    p = np.concatenate([around_the_circle(), grids.seam()])
    expect("cylinder_uv_atan", oracle.expect_cylinder_uv_atan(p), probe("cylinder_uv_atan", p), {"p": p},
           default_hint=ATAN, classes=grids.quadrants(p))


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_sphere_uv(probe, expect):
    """sphere_uv from pole to pole, radius 1 and 2, by quadrant and hemisphere"""
    p = np.concatenate([grids.sphere(radii=(1.0, 2.0)), grids.signed_zeros(), grids.around_seam_and_axes()])
    hemisphere = np.where(p[:, 2] > 0, ", north", np.where(p[:, 2] < 0, ", south", ", equator"))
    expect("sphere_uv", oracle.expect_sphere_uv(p), probe("sphere_uv", p), {"p": p},
           default_hint=SPHERE, classes=np.char.add(grids.quadrants(p), hemisphere))


@pytest.mark.points(1)
def test_planar_uv(probe, expect):
    """planar_uv on the square, beyond it and at signed zeros"""
    p = np.concatenate([grids.square(extent=1.5), grids.signed_zeros()])
    expect("planar_uv", oracle.expect_planar_uv(p), probe("planar_uv", p), {"p": p}, default_hint=PLANAR)


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_tile_index(probe, expect):
    """tile_index: one ulp either side of texel and tile edges, negative coordinates"""
    uv, s, n = (np.concatenate(a) for a in zip(grids.tiling(), grids.tile_edges()))
    expect("tile_index", oracle.expect_tile_index(uv, s, n), probe("tile_index", uv, s, n),
           {"uv": uv, "s": s, "n": n}, default_hint=TILE, classes=grids.tile_classes(uv, s, n))


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["cylinder", "sphere", "sphere_south"])
def test_render_curved(scene, render, compare_images):
    """render: the UV grid on a curved surface"""
    compare_images(scene, render(scene), SEAM)


@pytest.mark.points(1)
@pytest.mark.parametrize("scene", ["planar", "tiling"])
def test_render_flat(scene, render, compare_images):
    """render: planar projection and tiling"""
    compare_images(scene, render(scene), DISCONTINUOUS)
