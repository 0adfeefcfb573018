"""What the 05_environment tests share: the checks that compare a hook with its oracle's expectation
(`oracles.load("environment")`, recorded for the student package) on the inputs of autograder/directions.py, with
the hint and the input classes of each hook."""

from __future__ import annotations

import numpy as np

from autograder import oracles

oracle = oracles.load("environment")


def reflect_classes(I: np.ndarray, N: np.ndarray) -> np.ndarray:
    """(N,) the incidence of each row: head-on, oblique, grazing (|cos| < 0.1), or from behind the surface."""
    cos = np.sum(np.asarray(I, np.float64) * np.asarray(N, np.float64), axis=1) / np.linalg.norm(I, axis=1)
    return np.where(cos > 0, "from behind", np.where(cos < -0.99, "head-on", np.where(cos > -0.1, "grazing",
                                                                                         "oblique")))


def check_reflect_dir(probe, expect, I: np.ndarray, N: np.ndarray):
    return expect("reflect_dir", oracle.expect_reflect_dir(I, N), probe("reflect_dir", I, N), {"I": I, "N": N},
                  default_hint=oracle.REFLECT, classes=reflect_classes(I, N))


def check_cube_face_uv(probe, expect, R: np.ndarray):
    return expect("cube_face_uv", oracle.expect_cube_face_uv(R), probe("cube_face_uv", R), {"R": R},
                  default_hint=oracle.CUBE, classes=oracle.cube_classes(R))


def check_sphere_map_uv(probe, expect, R: np.ndarray):
    return expect("sphere_map_uv", oracle.expect_sphere_map_uv(R), probe("sphere_map_uv", R), {"R": R},
                  default_hint=oracle.SPHERE, classes=oracle.sphere_classes(R))


def check_sample_cube(probe, expect, faces: np.ndarray, R: np.ndarray):
    return expect("sample_cube", oracle.expect_sample_cube(faces, R), probe("sample_cube", R, texture=faces),
                  {"R": R}, default_hint=oracle.LOOKUP, classes=oracle.cube_classes(R))


def check_sample_sphere_map(probe, expect, image: np.ndarray, R: np.ndarray):
    return expect("sample_sphere_map", oracle.expect_sample_sphere_map(image, R),
                  probe("sample_sphere_map", R, texture=image), {"R": R}, default_hint=oracle.SPHERE_LOOKUP,
                  classes=oracle.sphere_classes(R))
