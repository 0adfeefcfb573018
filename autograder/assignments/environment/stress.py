"""05_environment's stress groups (cases.py's BUILDERS): the reflection at grazing incidence and at lengths 1e-30 to
1e30; cube_face_uv on the cube's edges and corners exactly (either face) and one ulp off them, on the axes with
signed zeros, at lengths 1e-30 to 1e30; the sphere map at R = (0, 0, −1), one ulp off it and at angles down to
1e-20 from it; the lookups on 1×1 and 8×8 faces of HDR, partly negative values. References: the float64 oracle
(autograder/assignments/environment/oracle.py) on the float32 inputs."""

from __future__ import annotations

import numpy as np

from autograder.assignments.environment import directions as grids
from autograder.assignments.environment import oracle
from framework.stress.model import Group

F32 = np.float32
SCALES = (1e-30, 1e-10, 1.0, 1e10, 1e30)


def _grazing(n: int = 400, seed: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Unit I at N·I = −10⁻¹ … −10⁻⁷, and exactly 0 (I in the tangent plane), for random unit N."""
    rng = np.random.default_rng(seed)
    normal = grids.sphere(n).astype(np.float64)
    t = rng.normal(size=(n, 3))
    t -= np.sum(t * normal, axis=1, keepdims=True) * normal
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    cos = -np.concatenate([10.0 ** -rng.uniform(1, 7, n - 40), np.zeros(40)])[:, None]
    return (cos * normal + np.sqrt(1 - cos**2) * t).astype(F32), normal.astype(F32)


def reflect_cases() -> list[Group]:
    i0, n0 = grids.reflect_inputs(seed=23)
    unit_i = i0 / np.linalg.norm(i0.astype(np.float64), axis=1, keepdims=True)
    out = []
    top = (1e34, 1e36, 1e38)  # the contract's edge: 2 (N·I) N stays finite for |I| ≤ 1e38
    for label, (i, n) in {"grazing: N·I = −1e-1 … −1e-7 and 0": _grazing(),
                          "|I| 1e-30 … 1e30, head-on to grazing": (
                              np.concatenate([unit_i * s for s in SCALES]).astype(F32),
                              np.tile(n0, (len(SCALES), 1))),
                          "|I| 1e34 … 1e38 (the contract's edge)": (
                              np.concatenate([unit_i * s for s in top]).astype(F32), np.tile(n0, (len(top), 1)))}.items():
        out.append(_reflect_group(label, i, n))
    return out


def reflect_dense_cases() -> list[Group]:
    """`texgl stress` (not --quick): grazing incidence 50 times denser, and the probes' I over 20 seeds at lengths
    1e-30 … 1e38."""
    i, n = _grazing(20_000, seed=30)
    rows = [grids.reflect_inputs(seed=s) for s in range(100, 120)]
    i0, n0 = np.concatenate([r[0] for r in rows]), np.concatenate([r[1] for r in rows])
    unit_i = i0 / np.linalg.norm(i0.astype(np.float64), axis=1, keepdims=True)
    lengths = (*SCALES, 1e38)
    far = np.concatenate([unit_i * s for s in lengths]).astype(F32), np.tile(n0, (len(lengths), 1))
    return [_reflect_group("grazing: N·I = −1e-1 … −1e-7 and 0, 20,000", i, n),
            _reflect_group("|I| 1e-30 … 1e38, head-on to grazing, 20 seeds", *far)]


def _reflect_group(label: str, i: np.ndarray, n: np.ndarray) -> Group:
    ref = oracle.reflect_dir(i, n)
    size = np.linalg.norm(i.astype(np.float64), axis=1, keepdims=True)
    low, high = -size * np.ones((1, 3)) * 1.0001, size * np.ones((1, 3)) * 1.0001  # |R| = |I|
    return Group("reflect_dir", label, [i, n], np.hstack([i, n]).astype(np.float64), ref, low, high,
                 unit=np.broadcast_to(size, ref.shape))


def _cube_group(label: str, r: np.ndarray, exact: bool = True) -> Group:
    r = r.astype(F32)
    ref = oracle.cube_face_uv(r)
    tie = oracle.major_faces(r).sum(axis=1) > 1
    n = len(r)
    return Group("cube_face_uv", label, [r], r.astype(np.float64), ref, np.zeros((n, 3)), np.tile([5, 1, 1], (n, 1)),
                 free=np.repeat(tie[:, None], 3, axis=1), exact=exact)


def cube_cases() -> list[Group]:
    edges = grids.edges_and_corners(steps=15)
    exact_ties = oracle.major_faces(edges).sum(axis=1) > 1
    d = grids.sphere(300)
    return [_cube_group("edges and corners exactly (either face)", edges[exact_ties]),
            _cube_group("one ulp off the edges and corners", edges[~exact_ties]),
            _cube_group("the axes, signed zeros", grids.axes()),
            _cube_group("|R| 1e-30 … 1e30", np.concatenate([d * F32(s) for s in SCALES])),
            _cube_group("components 0 or normal down to 2⁻¹²⁶ (the contract's edge)", _smallest_normals())]


def _smallest_normals() -> np.ndarray:
    """R whose largest component is the smallest normal float32 (and 2, 4 × it), the others 0 or normal: below it
    the device flushes a component to 0 (R = (1e-40, 0, 0) is the zero vector there: outside the contract)."""
    tiny = float(np.finfo(F32).tiny)
    rows = []
    for big in (tiny, 2 * tiny, 4 * tiny, 1e-37):
        for other in (0.0, tiny, -tiny, big / 2 if big / 2 >= tiny else 0.0):
            for axis in range(3):
                for sign in (1.0, -1.0):
                    r = np.full(3, other)
                    r[axis] = sign * big
                    rows.append(r)
    return np.array(rows)


def _sphere_group(label: str, r: np.ndarray) -> Group:
    r = r.astype(F32)
    exp = oracle.expect_sphere_map_uv(r)
    n = len(r)
    return Group("sphere_map_uv", label, [r], r.astype(np.float64), exp.value, np.zeros((n, 2)), np.ones((n, 2)),
                 free=exp.free)


def sphere_cases() -> list[Group]:
    i, n = _grazing()
    small = ((0.0, 1.05e-19, -3e-20, 1.2e-19, 1e-10), (0.0, 1.2e-19, -1.05e-19, 5e-20))
    tiny = np.array([[x, y, -1.0] for x in small[0] for y in small[1] if x or y])  # components whose squares flush to 0 (below 1.1e-19) next to R = (0, 0, −1)
    return [_sphere_group("R = (0, 0, −1), one ulp off, 1e-20 … 0.3 rad from it", grids.back_directions()),
            _sphere_group("R = (±1e-19…, ±1e-19…, −1): squares that flush to 0", tiny),
            _sphere_group("unit R over the sphere", grids.sphere(2000)),
            _sphere_group("R from grazing incidence", oracle.reflect_dir(i, n))]


def sphere_dense_cases() -> list[Group]:
    i, n = _grazing(20_000, seed=31)
    return [_sphere_group("unit R over the sphere, 100,000", grids.sphere(100_000)),
            _sphere_group("R from grazing incidence, 20,000", oracle.reflect_dir(i, n))]


def _hdr_strip(w: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return (rng.uniform(-1.0, 1.0, (6 * w, w, 4)) * 10.0 ** rng.uniform(-2, 4, (6 * w, w, 1))).astype(F32)


def _lookup_group(hook: str, label: str, image: np.ndarray, r: np.ndarray, expect) -> Group:
    r = r.astype(F32)
    exp = expect(image, r)
    n = len(r)
    lo, hi = float(image.min()), float(image.max())
    return Group(hook, label, [r], r.astype(np.float64), exp.value, np.full((n, 4), lo), np.full((n, 4), hi),
                 free=exp.free, unit=max(hi - lo, 1e-30), texture=image)


def lookup_cases() -> list[Group]:
    r = grids.face_directions()
    return [_lookup_group("sample_cube", f"{w}×{w}: HDR faces ±1e-2 … ±1e4; the sphere, edges, lengths",
                          _hdr_strip(w, w), r, oracle.expect_sample_cube) for w in (1, 8, 128)]


def sphere_lookup_cases() -> list[Group]:
    image = _hdr_strip(16, 4)[:16]
    r = np.concatenate([grids.sphere(800), grids.back_directions()])
    return [_lookup_group("sample_sphere_map", "16×16: HDR map; the sphere, and near R = (0, 0, −1)", image, r,
                          oracle.expect_sample_sphere_map)]


def sphere_lookup_dense_cases() -> list[Group]:
    image = _hdr_strip(16, 4)[:16]
    return [_lookup_group("sample_sphere_map", "16×16: HDR map; the sphere, 100,000", image, grids.sphere(100_000),
                          oracle.expect_sample_sphere_map)]


STRESS = {"reflect_dir": reflect_cases, "cube_face_uv": cube_cases, "sphere_map_uv": sphere_cases,
          "sample_cube": lookup_cases, "sample_sphere_map": sphere_lookup_cases}
# the READMEs' maxima: the tests' domains with 20 to 50 times the points (the full run only)
LARGE = {"reflect_dir": reflect_dense_cases, "sphere_map_uv": sphere_dense_cases,
         "sample_sphere_map": sphere_lookup_dense_cases}
