"""What the 05_environment tests share: the checks that compare a hook with its oracle's expectation
(`oracles.load("environment")`, recorded for the student package) on the inputs of autograder/assignments/environment/directions.py, with
the hint and the input classes of each hook."""

from __future__ import annotations

import dataclasses

import numpy as np

from autograder import oracles
from framework.oracles.expect import Expectation

oracle = oracles.load("environment")


def reflect_classes(I: np.ndarray, N: np.ndarray) -> np.ndarray:
    """(N,) the incidence of each row: head-on, oblique, grazing (|cos| < 0.1), or from behind the surface; the
    lengths at the ends (1e-30, 1e30) apart."""
    i = np.asarray(I, np.float64)
    length = np.linalg.norm(i, axis=1)
    cos = np.sum(i * np.asarray(N, np.float64), axis=1) / length
    names = np.where(cos > 0, "from behind", np.where(cos < -0.99, "head-on", np.where(cos > -0.1, "grazing",
                                                                                          "oblique")))
    return np.where((length < 1e-20) | (length > 1e20), "|I| of 1e-30 or 1e30", names)


def check_reflect_dir(probe, expect, I: np.ndarray, N: np.ndarray):
    return expect("reflect_dir", oracle.expect_reflect_dir(I, N), probe("reflect_dir", I, N), {"I": I, "N": N},
                  default_hint=oracle.REFLECT, classes=reflect_classes(I, N))


TIED = 3  # at most three faces tie (a corner)


def _row(exp: Expectation, rows: np.ndarray, other: Expectation, from_rows: np.ndarray) -> Expectation:
    """`exp` with its `rows` taken from `other`'s `from_rows` (the value, the interval, the bounds and each mistake's
    rows: both come from one oracle function, so their mistakes are the same formulas in the same order)."""
    def put(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        a = a.copy()
        a[rows] = b[from_rows]
        return a

    mistakes = tuple(dataclasses.replace(m, value=put(m.value, o.value), low=put(m.low, o.low),
                                         high=put(m.high, o.high)) for m, o in zip(exp.mistakes, other.mistakes))
    return dataclasses.replace(exp, value=put(exp.value, other.value), low=put(exp.low, other.low),
                               high=put(exp.high, other.high), mistakes=mistakes,
                               bounds=tuple(put(a, b) for a, b in zip(exp.bounds, other.bounds)))


def check_cube_face_uv(probe, expect, R: np.ndarray):
    """Where faces tie, each tied row is judged against the tied face the hook chose, if it chose one (the
    expectations of every tied face come from the oracle on R alone; the choice between them is the judge's)."""
    probed = probe("cube_face_uv", R)
    exp = oracle.expect_cube_face_uv(R)
    tie = np.flatnonzero(oracle.major_faces(R).sum(axis=1) > 1)
    chosen = np.asarray(probed.values)[tie, 0]
    for pick in range(1, TIED if tie.size else 1):
        other = oracle.expect_cube_face_uv(R[tie], pick)
        hit = chosen == other.value[:, 0]
        exp = _row(exp, tie[hit], other, np.flatnonzero(hit))
    return expect("cube_face_uv", exp, probed, {"R": R}, default_hint=oracle.CUBE, classes=face_and_length_classes(R))


def face_and_length_classes(R: np.ndarray) -> np.ndarray:
    """The oracle's classes (the face), the lengths at the ends of the range apart (|R| ≤ 1e-20, ≥ 1e20)."""
    length = np.linalg.norm(np.asarray(R, np.float64), axis=1)
    end = np.where(length <= 1e-19, ", |R| ≤ 1e-20", np.where(length >= 1e19, ", |R| ≥ 1e20", ""))
    return np.char.add(oracle.cube_classes(R), end)


RIM_TOL = 1e-6  # |(s, t) − (½, ½)| within this of ½: a rim point computed in float32 (a few ulps of 1)


def on_the_rim(exp: Expectation, got: np.ndarray) -> Expectation:
    """Where the oracle leaves (s, t) free (R = (0, 0, −1), m = 0), the README prescribes a kind of answer, a point
    of the rim |(s, t) − (½, ½)| = ½: those rows are judged against the rim point nearest the hook's own (s, t), so
    any rim point passes and anything else (the centre, a point inside, NaN) fails."""
    rim = np.flatnonzero(exp.free.any(axis=1)) if exp.free is not None else np.array([], int)
    if not rim.size:
        return exp
    g = np.asarray(got, np.float64)[rim, :2]
    d = g - 0.5
    r = np.hypot(d[:, 0], d[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        nearest = np.where((r > 0)[:, None], 0.5 + 0.5 * d / r[:, None], [1.0, 0.5])
    value, low, high, free = exp.value.copy(), exp.low.copy(), exp.high.copy(), exp.free.copy()
    value[rim], low[rim], high[rim], free[rim] = nearest, nearest - RIM_TOL, nearest + RIM_TOL, False
    return dataclasses.replace(exp, value=value, low=low, high=high, free=free)


def check_sphere_map_uv(probe, expect, R: np.ndarray):
    probed = probe("sphere_map_uv", R)
    exp = on_the_rim(oracle.expect_sphere_map_uv(R), probed.values)
    return expect("sphere_map_uv", exp, probed, {"R": R}, default_hint=oracle.SPHERE, classes=oracle.sphere_classes(R))


def check_sample_cube(probe, expect, faces: np.ndarray, R: np.ndarray):
    return expect("sample_cube", oracle.expect_sample_cube(faces, R), probe("sample_cube", R, texture=faces),
                  {"R": R}, default_hint=oracle.LOOKUP, classes=face_and_length_classes(R))


def check_sample_sphere_map(probe, expect, image: np.ndarray, R: np.ndarray):
    return expect("sample_sphere_map", oracle.expect_sample_sphere_map(image, R),
                  probe("sample_sphere_map", R, texture=image), {"R": R}, default_hint=oracle.SPHERE_LOOKUP,
                  classes=oracle.sphere_classes(R))
