"""05_environment, hidden tests (not shipped): other normals and incidences, other directions and lengths, the
lookups on other face sizes (5×5, a 1×1 per face), a mirror teapot with Fresnel's term and two mirrors."""

import numpy as np
import pytest

from autograder.assignments.environment import directions as d
from autograder.assignments.environment import checks as env
from autograder.rules import ENVIRONMENT

pytestmark = pytest.mark.hidden


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_reflect_dir_other_inputs(probe, expect):
    """reflect_dir on other normals and incidences"""
    env.check_reflect_dir(probe, expect, *d.reflect_inputs(seed=17))


@pytest.mark.points(2)
@pytest.mark.partial_credit
def test_cube_face_uv_dense(probe, expect):
    """cube_face_uv on 4000 directions, and on the edges at other points"""
    env.check_cube_face_uv(probe, expect, np.concatenate([d.sphere(4000), d.edges_and_corners(steps=23)]))


@pytest.mark.points(1)
@pytest.mark.partial_credit
def test_sphere_map_uv_dense(probe, expect):
    """sphere_map_uv on 3000 directions and around R = (0, 0, −1)"""
    env.check_sphere_map_uv(probe, expect, np.concatenate([d.sphere(3000), d.back_directions()]))


@pytest.mark.points(1)
@pytest.mark.parametrize("w", [5, 1])
def test_sample_cube_other_sizes(w, probe, expect):
    """sample_cube on 5×5 and 1×1 faces"""
    env.check_sample_cube(probe, expect, d.strip(w, seed=w), d.face_directions())


@pytest.mark.points(2)
@pytest.mark.parametrize("scene", ["mirror_teapot_fresnel", "two_mirrors"])
def test_render_hidden(scene, render, compare_images):
    """render: a mirror teapot with Fresnel's term (sphere map), two mirrors sharing one capture"""
    compare_images(scene, render(scene), ENVIRONMENT)
