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

from framework.oracles.expect import (EPS32, Expectation, Mistake, mistake, tolerance_from_float32, unsigned_rem,
                                      with_mistakes)

TWO_PI = 2.0 * np.pi
TINY32 = 2.0**-126  # float32's smallest normal: below it x² + y² flushes to 0 on a GPU, so u is undefined

# Absolute floors (see tests/solutions/test_mapping.py for the errors measured on llvmpipe): GLSL gives
# acos/atan "undefined precision"; these are far below any mistake (a wrong branch moves u by ≥ 0.1).
FLOOR_ANGLE = 3e-4  # u (turns), the sphere's v (half turns): llvmpipe's acos/asin are off by up to 1.25e-4 here
FLOOR_LINEAR = 1e-6
REL_RATIO = 16 * EPS32  # x/r and z/r: a square, a sum, a square root and a division, each ≤ 2.5 ulp in GLSL


UV = ("u", "v")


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
    exp = Expectation(
        value=np.stack([u, v[:, 0]], axis=1), low=np.stack([ulo, vlo[:, 0]], axis=1),
        high=np.stack([uhi, vhi[:, 0]], axis=1), period=(1.0, None),
        free=np.stack([free, np.zeros(n, bool)], axis=1),
        bounds=(np.array([[0.0, -np.inf]]).repeat(n, 0), np.array([[1.0, np.inf]]).repeat(n, 0)), components=UV)
    return with_mistakes(exp, _u_mistakes(exp, x, y, arccos_form=True) + _v_cylinder_mistakes(exp, z)
                         + _swapped(exp))


def expect_cylinder_uv_atan(p) -> Expectation:
    x, y, z = _xyz(p)
    exp = expect_cylinder_uv(p)
    return with_mistakes(exp, _atan_mistakes(exp, x, y) + _u_mistakes(exp, x, y, arccos_form=False)
                         + _v_cylinder_mistakes(exp, z) + _swapped(exp))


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
    exp = Expectation(
        value=np.stack([u, v], axis=1), low=np.stack([ulo, vlo[:, 0] + dv], axis=1),
        high=np.stack([uhi, vhi[:, 0] + dv], axis=1), period=(1.0, None),
        free=np.stack([ufree | vfree, vfree], axis=1),
        bounds=(np.array([[0.0, 0.0]]).repeat(n, 0), np.array([[1.0, 1.0]]).repeat(n, 0)), components=UV)
    return with_mistakes(exp, _u_mistakes(exp, x, y, arccos_form=True) + _sphere_u_mistakes(exp, x, y, z)
                         + _v_sphere_mistakes(exp, x, y, z) + _swapped(exp))


def expect_planar_uv(p) -> Expectation:
    x, y, _ = _xyz(p)
    value, low, high = _linear(lambda x_, y_: np.stack([(x_ + 1.0) * 0.5, (y_ + 1.0) * 0.5], axis=1), [x, y])
    exp = Expectation(value=value, low=low, high=high, components=UV)
    return with_mistakes(exp, _planar_mistakes(exp, x, y, _xyz_z(p)) + _swapped(exp))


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
    exp = Expectation(value=value, low=low, high=high, period=(nn[:, 0], nn[:, 1]),
                      bounds=(np.zeros_like(nn), nn - 1), components=("i", "j"))
    return with_mistakes(exp, _tile_mistakes(exp, uv, s, nn))


# --- mistakes: the wrong formulas students write, on the same inputs (the judge names the one an output matches)

Y_NEG = "the y < 0 branch is missing: there u = 1 − arccos(x/r)/2π"
MIRRORED = "u runs the wrong way round (from +x towards −y): u = arccos(x/r)/2π is the y ≥ 0 branch"
NORMALISE = "a forgotten normalisation: arccos(x/r) with r = √(x² + y²), not arccos(x)"
RADIANS = "u is an angle in radians: divide by 2π, u is in turns (0 ≤ u < 1)"
HALF_TURNS = "u = arccos(x/r)/π is half turns: divide by 2π"
SWAPPED_UV = "u and v are swapped"
ATAN_NEG = "atan(y, x) is negative for y < 0: add one turn there, so u is in [0, 1)"
ATAN_HALF = "atan(y/x) only covers half the circle (it cannot tell x < 0 from x > 0): use atan(y, x)"
ATAN_SWAPPED = "atan(x, y): GLSL's two-argument atan takes y first, atan(y, x)"
SPHERE_U_R = "u from x/|p| (the sphere's r): u uses r = √(x² + y²), the distance to the axis"
SPHERE_V_NORMALISE = "v = arccos(z/r)/π with r = |p|, not arccos(z)"
SPHERE_V_SOUTH = "v measured from the south pole: v = θ/π is 0 at the north pole (z = r) and 1 at the south"
SPHERE_V_TWO_PI = "v = θ/π (θ runs over half a turn), not θ/2π"
SPHERE_V_AXIS_R = "v = arccos(z/r) with r = |p| = √(x² + y² + z²), not √(x² + y²)"
V_HALF = "v = z/2: add 1 before halving, v = (z + 1)/2"
V_RAW = "v = z: v = (z + 1)/2 maps z = −1 … 1 onto 0 … 1"
V_FLIPPED = "v upside down: v = (z + 1)/2 is 0 at z = −1"
PLANAR_RAW = "u = x, v = y: the square −1 … 1 must map onto 0 … 1, u = (x + 1)/2"
PLANAR_HALF = "u = x/2: add 1 before halving, u = (x + 1)/2"
PLANAR_Z = "a projection along z: v = (y + 1)/2 comes from y, not from z"
PLANAR_FLIP = "v upside down: v = (y + 1)/2 is 0 at y = −1"
TILE_FMOD = ("a negative coordinate: the modulo must be positive (−0.5 mod 4 = 3.5): C's fmod follows the sign "
             "of x; GLSL's mod(x, n) = x − n·⌊x/n⌋ does not")
TILE_INT_REM = ("a negative coordinate: the modulo must be positive (−1 mod 4 = 3): the integer % is undefined "
                "for negative operands")
TILE_NO_S = "s is forgotten: the texture repeats s times, i = ⌊(u·s·n_x) mod n_x⌋"
TILE_ROUND = "round(u·s·n) picks the nearer texel edge: the texel containing it is ⌊u·s·n⌋"
TILE_SWAP_N = "n_x and n_y swapped: i runs along u over n_x texels, j along v over n_y"
TILE_MOD_UP = ("⌊mod(u·s·n, n)⌋ can be n: just below a multiple of n, mod(x, n) rounds up to n in float32; take "
               "⌊u·s·n⌋ first, then the modulo (or clamp to n − 1)")


def _uv(u, v) -> np.ndarray:
    return np.stack([u, v], axis=1)


def _xyz_z(p) -> np.ndarray:
    return _xyz(p)[2]


def _arccos_u(x, y, r) -> np.ndarray:
    """The slides' two branches from the ratio x/r (r = 0: u = 0, as the guarded solution)."""
    a = np.arccos(np.clip(_ratio(x, r), -1.0, 1.0)) / TWO_PI
    return np.where(y >= 0.0, a, 1.0 - a)


def _u_mistakes(exp: Expectation, x, y, arccos_form: bool) -> tuple:
    u, v = exp.value[:, 0], exp.value[:, 1]
    r = np.hypot(x, y)
    a = np.arccos(np.clip(_ratio(x, r), -1.0, 1.0)) / TWO_PI
    # in radians: the form's own angle left undivided (arccos's two branches, or atan's angle, a turn added or not)
    radians = np.where(y >= 0.0, a * TWO_PI, 1.0 - a * TWO_PI) if arccos_form else np.arctan2(y, x)
    found = [mistake(exp, MIRRORED, _uv(1.0 - u, v), compared=(0,)),
             mistake(exp, RADIANS, _uv(radians, v), compared=(0,))]
    if arccos_form:
        xc = np.arccos(np.clip(x, -1.0, 1.0)) / TWO_PI
        found = [mistake(exp, Y_NEG, _uv(a, v), compared=(0,)),
                 mistake(exp, NORMALISE, _uv(np.where(y >= 0.0, xc, 1.0 - xc), v), compared=(0,)),
                 mistake(exp, HALF_TURNS, _uv(np.where(y >= 0.0, 2 * a, 1.0 - 2 * a), v), compared=(0,))] + found
    return tuple(found)


def _atan_mistakes(exp: Expectation, x, y) -> tuple:
    v = exp.value[:, 1]
    raw = np.arctan2(y, x) / TWO_PI
    with np.errstate(divide="ignore", invalid="ignore"):
        half = np.arctan(y / x) / TWO_PI
    half = np.where(np.isfinite(half), half, np.where(y >= 0, 0.25, -0.25))
    return (mistake(exp, ATAN_NEG, _uv(raw, v), compared=(0,), periodic=False),
            mistake(exp, ATAN_HALF, _uv(np.where(half < 0.0, half + 1.0, half), v), compared=(0,)),
            mistake(exp, ATAN_SWAPPED, _uv(_turn(x, y), v), compared=(0,)))


def _v_cylinder_mistakes(exp: Expectation, z) -> tuple:
    u = exp.value[:, 0]
    return (mistake(exp, V_HALF, _uv(u, z * 0.5), compared=(1,)),
            mistake(exp, V_RAW, _uv(u, z), compared=(1,)),
            mistake(exp, V_FLIPPED, _uv(u, (1.0 - z) * 0.5), compared=(1,)))


def _sphere_u_mistakes(exp: Expectation, x, y, z) -> tuple:
    return (mistake(exp, SPHERE_U_R, _uv(_arccos_u(x, y, np.sqrt(x * x + y * y + z * z)), exp.value[:, 1]),
                    compared=(0,)),)


def _v_sphere_mistakes(exp: Expectation, x, y, z) -> tuple:
    u, v = exp.value[:, 0], exp.value[:, 1]
    return (mistake(exp, SPHERE_V_NORMALISE, _uv(u, np.arccos(np.clip(z, -1.0, 1.0)) / np.pi), compared=(1,)),
            mistake(exp, SPHERE_V_SOUTH, _uv(u, 1.0 - v), compared=(1,)),
            mistake(exp, SPHERE_V_TWO_PI, _uv(u, v * 0.5), compared=(1,)),
            mistake(exp, SPHERE_V_AXIS_R, _uv(u, np.arccos(np.clip(_ratio(z, np.hypot(x, y)), -1.0, 1.0)) / np.pi),
                    compared=(1,)))


def _planar_mistakes(exp: Expectation, x, y, z) -> tuple:
    u, v = exp.value[:, 0], exp.value[:, 1]
    return (mistake(exp, PLANAR_RAW, _uv(x, y)), mistake(exp, PLANAR_HALF, _uv(x * 0.5, y * 0.5)),
            mistake(exp, PLANAR_Z, _uv(u, (z + 1.0) * 0.5), compared=(1,)),
            mistake(exp, PLANAR_FLIP, _uv(u, 1.0 - v), compared=(1,)))


def _swapped(exp: Expectation) -> tuple:
    """u where v goes and v where u goes, each with its own slack (u's arccos rounds more than v's (z + 1)/2)."""
    return (Mistake(SWAPPED_UV, exp.value[:, ::-1], exp.low[:, ::-1], exp.high[:, ::-1], periodic=False),)


def _tile_mistakes(exp: Expectation, uv, s, n) -> tuple:
    x = uv * s * n
    with np.errstate(invalid="ignore"):
        x32 = (uv.astype(np.float32) * s.astype(np.float32)) * n.astype(np.float32)  # as the hook computes it
        n32 = n.astype(np.float32)
        rounded_up = np.floor(x32 - n32 * np.floor(x32 / n32)).astype(np.float64)
    return (mistake(exp, TILE_FMOD, np.floor(np.fmod(x, n)), periodic=False),
            mistake(exp, TILE_INT_REM, np.fmod(np.floor(x), n), periodic=False),
            mistake(exp, TILE_INT_REM, unsigned_rem(np.floor(x), n), periodic=False),
            _either(mistake(exp, TILE_MOD_UP, rounded_up, periodic=False), exp.value),
            mistake(exp, TILE_NO_S, np.floor(np.mod(uv * n, n))),
            mistake(exp, TILE_ROUND, np.mod(np.round(x), n)),
            mistake(exp, TILE_SWAP_N, np.floor(np.mod(uv * s * n[:, ::-1], n[:, ::-1]))),
            mistake(exp, TILE_SWAP_N, np.clip(np.floor(np.mod(uv * s * n[:, ::-1], n[:, ::-1])), 0, n - 1)))


def _either(m: Mistake, right: np.ndarray) -> Mistake:
    """The mistake's interval widened to hold the right value too: where float32 rounds one way or the other (a
    modulo that rounds up to n on one GPU and not on another), the output may be either, and being right there
    does not contradict the mistake."""
    return Mistake(m.hint, m.value, np.minimum(m.low, right), np.maximum(m.high, right), m.periodic)
