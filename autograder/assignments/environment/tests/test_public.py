"""05_environment, public tests: each hook probed alone against the oracle on input classes through its pitfalls
(grazing and head-on incidence; a dense sphere of directions, the cube's edges and corners exactly and one ulp
either side, the axes with signed zeros, tiny and huge lengths; the sphere map's singular direction R = (0, 0, −1)
and its neighbours), the lookups in a strip of six random faces and in a sphere map, then renders of a mirror
sphere (cube and sphere map). A failure names the mistake the output matches (the oracle's `mistakes`)."""

import numpy as np
import pytest

from autograder.assignments.environment import directions as d
from autograder.assignments.environment import checks as env
from autograder.rules import ENVIRONMENT


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_reflect_dir(probe, expect):
    """reflect_dir from head-on to grazing incidence (and from behind), |I| from 1e-30 to 1e30"""
    env.check_reflect_dir(probe, expect, *d.reflect_inputs(seed=5))


@pytest.mark.points(3)
@pytest.mark.partial_credit
def test_cube_face_uv_sphere(probe, expect):
    """cube_face_uv on 1500 directions spread over the sphere, by face"""
    env.check_cube_face_uv(probe, expect, d.sphere(1500))


@pytest.mark.points(2)
def test_cube_face_uv_edges_and_corners(probe, expect):
    """cube_face_uv on the cube's edges and corners (either face), one ulp either side (one face), the axes"""
    env.check_cube_face_uv(probe, expect, np.concatenate([d.edges_and_corners(), d.axes()]))


@pytest.mark.points(1)
def test_cube_face_uv_lengths(probe, expect):
    """cube_face_uv at lengths 1e-30 to 1e30: only the direction matters"""
    env.check_cube_face_uv(probe, expect, d.lengths(d.sphere(120)))


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_sphere_map_uv(probe, expect):
    """sphere_map_uv on 800 unit directions, front, side and back"""
    env.check_sphere_map_uv(probe, expect, d.sphere(800))


@pytest.mark.points(1)
def test_sphere_map_uv_singularity(probe, expect):
    """sphere_map_uv at R = (0, 0, −1) (m = 0: a point of the rim, finite), one ulp off, and around it"""
    env.check_sphere_map_uv(probe, expect, d.back_directions())


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_sample_cube(probe, expect):
    """sample_cube on six random 8×8 faces (each of its own brightness), over the sphere and at the edges"""
    env.check_sample_cube(probe, expect, d.strip(8, seed=9), d.face_directions())


@pytest.mark.points(1)
def test_sample_sphere_map(probe, expect):
    """sample_sphere_map on a random 16×16 map, over the sphere and near R = (0, 0, −1)"""
    image = np.random.default_rng(2).random((16, 16, 4)).astype(np.float32)
    env.check_sample_sphere_map(probe, expect, image, np.concatenate([d.sphere(500), d.back_directions()]))


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["mirror_cube", "mirror_sphere_map"])
def test_render_mirror(scene, render, compare_images):
    """render: a mirror sphere among textured objects (the capture, then your hooks)"""
    compare_images(scene, render(scene), ENVIRONMENT)
