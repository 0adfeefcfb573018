"""Oracles for 01_mapping: the slides' intermediate functions ("Mappings par une fonction intermédiaire")
and tiling, in float64, with the intervals a float32 implementation may land in.

Conventions (slides "Mapping d'un rectangle à un cylindre / à une sphère"): the cylinder and the sphere are
centred on the origin, axis along z; u runs around the axis from the +x direction towards +y, in [0, 1);
cylinder v = (z + 1)/2; sphere v = θ/π with θ the polar angle from +z (v = 0 at the north pole).
The values use the well-conditioned forms (atan2); the intervals are spread over the slides' arccos forms,
the worst-conditioned correct ones, so every correct implementation is inside.
"""

from __future__ import annotations

import numpy as np

from framework.oracles.expect import EPS32, Expectation, tolerance_from_float32

TWO_PI = 2.0 * np.pi
TINY32 = 2.0**-126  # float32's smallest normal: below it x² + y² flushes to 0 on a GPU, so u is undefined

# Absolute floors (see tests/solutions/test_mapping.py for the errors measured on llvmpipe): GLSL gives
# acos/atan "undefined precision"; these are far below any mistake (a wrong branch moves u by ≥ 0.1).
FLOOR_ANGLE = 3e-4  # u (turns), the sphere's v (half turns): llvmpipe's acos/asin are off by up to 1.25e-4 here
FLOOR_LINEAR = 1e-6
REL_RATIO = 16 * EPS32  # x/r and z/r: a square, a sum, a square root and a division, each ≤ 2.5 ulp in GLSL


def _f32(a) -> np.ndarray:
    """The probe passes float32 arguments: evaluate the oracle at exactly those values."""
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def _xyz(p):
    p = _f32(p)
    return p[:, 0], p[:, 1], p[:, 2]


# --- values -------------------------------------------------------------------------------------------

def _turn(y, x):
    """The angle of (x, y) from +x towards +y, in turns, in [0, 1): atan2 brought into [0, 2π)."""
    u = np.arctan2(y, x) / TWO_PI
    return np.where(u < 0.0, u + 1.0, u) % 1.0


def cylinder_uv(p) -> np.ndarray:
    """(N, 2): u = arccos(x/r)/2π if y ≥ 0 else 1 − arccos(x/r)/2π (r = √(x²+y²)) = atan2(y, x)/2π mod 1;
    v = (z + 1)/2 (slide "Mapping d'un rectangle à un cylindre"). u = 0 on the axis (where it is free)."""
    x, y, z = _xyz(p)
    return np.stack([_turn(y, x), (z + 1.0) * 0.5], axis=1)


def cylinder_uv_atan(p) -> np.ndarray:
    """The same mapping (the slide's "ou encore u = tan⁻¹(y/x)", over the whole circle): equal values."""
    return cylinder_uv(p)


def sphere_uv(p) -> np.ndarray:
    """(N, 2): u as the cylinder's; v = arccos(z/r)/π = atan2(√(x²+y²), z)/π, r = |p| (slide "Mapping d'un
    rectangle à une sphère"): v = 0 at the north pole (0, 0, +r), 1 at the south pole."""
    x, y, z = _xyz(p)
    return np.stack([_turn(y, x), np.arctan2(np.hypot(x, y), z) / np.pi], axis=1)


def planar_uv(p) -> np.ndarray:
    """(N, 2): the projection along z of the square −1 ≤ x, y ≤ 1 onto [0, 1]²: u = (x+1)/2, v = (y+1)/2."""
    x, y, _ = _xyz(p)
    return np.stack([(x + 1.0) * 0.5, (y + 1.0) * 0.5], axis=1)


def tile_index(uv, s, n) -> np.ndarray:
    """(N, 2) texel indices (as float64) of an n_x × n_y texture repeated s times (slide "Tiling"):
    i = ⌊(u·s·n_x) mod n_x⌋, j = ⌊(v·s·n_y) mod n_y⌋, with the positive (floor) modulo, so 0 ≤ i < n_x."""
    x = _f32(uv)[:, :2] * _f32(s)[:, :2] * np.asarray(n, dtype=np.float64)[:, :2]
    n = np.asarray(n, dtype=np.float64)[:, :2]
    return np.floor(np.mod(x, n)) % n  # np.mod on floats is floor-based (follows n's sign)


# --- expectations -------------------------------------------------------------------------------------

def _u_arccos(x, y, c):
    """The slides' arccos form of u, evaluated at a (perturbed) ratio c = x/r: used only to spread."""
    a = np.arccos(np.clip(c, -1.0, 1.0)) / TWO_PI
    return np.where(y < 0.0, 1.0 - a, a)


def _ratio(a, r):
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(r > 0.0, a / np.where(r > 0.0, r, 1.0), 1.0)


def _expect_u(x, y):
    """u's value, interval (modulo 1) and freedom, for the cylinder and the sphere alike."""
    c = _ratio(x, np.hypot(x, y))
    _, lo, hi = tolerance_from_float32(lambda x_, y_, c_: _u_arccos(x_, y_, c_), [x, y, c],
                                       rel=[4 * EPS32, 4 * EPS32, REL_RATIO], floor=FLOOR_ANGLE, period=(1.0,),
                                       out_rel=0.0)
    value = _turn(y, x)
    # centre the interval on the stable value (the arccos form and atan2 agree to float64 rounding)
    d = value - _u_arccos(x, y, c)
    d -= np.round(d)
    free = x * x + y * y < TINY32
    return value, lo[:, 0] + d, hi[:, 0] + d, free


def _linear(f, args, floor=FLOOR_LINEAR):
    return tolerance_from_float32(f, args, floor=floor)


def expect_cylinder_uv(p) -> Expectation:
    """u periodic (period 1) and within [0, 1]; u free on the axis (x² + y² below float32's range)."""
    x, y, z = _xyz(p)
    u, ulo, uhi, free = _expect_u(x, y)
    v, vlo, vhi = _linear(lambda z_: (z_ + 1.0) * 0.5, [z])
    n = len(x)
    return Expectation(
        value=np.stack([u, v[:, 0]], axis=1), low=np.stack([ulo, vlo[:, 0]], axis=1),
        high=np.stack([uhi, vhi[:, 0]], axis=1), period=(1.0, None),
        free=np.stack([free, np.zeros(n, bool)], axis=1),
        bounds=(np.array([[0.0, -np.inf]]).repeat(n, 0), np.array([[1.0, np.inf]]).repeat(n, 0)))


def expect_cylinder_uv_atan(p) -> Expectation:
    return expect_cylinder_uv(p)


def expect_sphere_uv(p) -> Expectation:
    """u as the cylinder's (free at the poles); v = θ/π spread over the arccos(z/r) form, whose float32
    error near the poles is ≈ √(2ε)/π (acos(1 − ε) ≈ √(2ε)); everything free at the origin."""
    x, y, z = _xyz(p)
    u, ulo, uhi, ufree = _expect_u(x, y)
    r = np.sqrt(x * x + y * y + z * z)
    cz = _ratio(z, r)
    _, vlo, vhi = tolerance_from_float32(lambda cz_: np.arccos(np.clip(cz_, -1.0, 1.0)) / np.pi, [cz],
                                         rel=REL_RATIO, floor=FLOOR_ANGLE, out_rel=0.0)
    v = np.arctan2(np.hypot(x, y), z) / np.pi
    dv = v - np.arccos(np.clip(cz, -1.0, 1.0)) / np.pi
    vfree = x * x + y * y + z * z < TINY32
    n = len(x)
    return Expectation(
        value=np.stack([u, v], axis=1), low=np.stack([ulo, vlo[:, 0] + dv], axis=1),
        high=np.stack([uhi, vhi[:, 0] + dv], axis=1), period=(1.0, None),
        free=np.stack([ufree | vfree, vfree], axis=1),
        bounds=(np.array([[0.0, 0.0]]).repeat(n, 0), np.array([[1.0, 1.0]]).repeat(n, 0)))


def expect_planar_uv(p) -> Expectation:
    x, y, _ = _xyz(p)
    value, low, high = _linear(lambda x_, y_: np.stack([(x_ + 1.0) * 0.5, (y_ + 1.0) * 0.5], axis=1), [x, y])
    return Expectation(value=value, low=low, high=high)


def expect_tile_index(uv, s, n, rel: float = 4 * EPS32) -> Expectation:
    """Either neighbouring index is accepted where u·s·n is within float32 rounding (`rel`, relative, of
    the product) of an integer; the index is compared modulo n and must be a valid index, 0 ≤ i ≤ n − 1."""
    uv, s = _f32(uv)[:, :2], _f32(s)[:, :2]
    nn = np.asarray(n, dtype=np.float64)[:, :2]
    x = uv * s * nn
    slack = rel * np.abs(x) + 1e-30
    a, b = np.floor(x - slack), np.floor(x + slack)
    value = np.floor(x) % nn
    low = value + (a - np.floor(x))
    high = value + (b - np.floor(x))
    everything = (b - a) >= nn - 1  # the rounding spans a whole period: any valid index
    low = np.where(everything, 0.0, low)
    high = np.where(everything, nn - 1, high)
    return Expectation(value=value, low=low, high=high, period=(nn[:, 0], nn[:, 1]),
                       bounds=(np.zeros_like(nn), nn - 1))
