"""Oracles for 05_environment (slides "Texture d'environnement"): the reflected direction, GL's cube-map face
selection (GL 4.6 §8.13, table 8.19), GL's sphere map (compatibility profile §12.1.3) and the lookups in the
six faces' strip and in the sphere map, in float64, with the intervals a float32 implementation may land in and
the outputs of the usual wrong formulas (the judge names the one a rejected output matches).

Written from the specification's tables, not from the GLSL solution. Directions are float32 inputs evaluated
exactly in float64.
"""

from __future__ import annotations

import numpy as np

from framework.oracles.expect import EPS32, Expectation, mistake, tolerance_from_float32, with_mistakes
from autograder.assignments.reconstruction.oracle import sample_bilinear

FACES = ("+X", "−X", "+Y", "−Y", "+Z", "−Z")  # GL's order: POSITIVE_X … NEGATIVE_Z = 0 … 5
# table 8.19: per face, (major axis, its sign, s_c as (axis, sign), t_c as (axis, sign))
TABLE = (
    (0, +1, (2, -1), (1, -1)),  # +X: s_c = −r_z, t_c = −r_y
    (0, -1, (2, +1), (1, -1)),  # −X: s_c = +r_z, t_c = −r_y
    (1, +1, (0, +1), (2, +1)),  # +Y: s_c = +r_x, t_c = +r_z
    (1, -1, (0, +1), (2, -1)),  # −Y: s_c = +r_x, t_c = −r_z
    (2, +1, (0, +1), (1, -1)),  # +Z: s_c = +r_x, t_c = −r_y
    (2, -1, (0, -1), (1, -1)),  # −Z: s_c = −r_x, t_c = −r_y
)
AXES = "xyz"
TINY32 = 2.0**-126  # below it a float32 square flushes to 0 on the device
ST_REL = 8 * EPS32  # s_c/|m_a|: a division (2.5 ulp in GLSL), then + 1 and × ½
ST_FLOOR = 4 * EPS32
SAMPLER_TOL = 1e-4  # GL's LINEAR weights on float textures (llvmpipe: < 2e-5), as 03's samplers
FST = ("face", "s", "t")


def _f32(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float32).astype(np.float64).reshape(len(a), -1)[:, :3]


# --- reflect_dir ---------------------------------------------------------------------------------------------

def reflect_dir(I, N) -> np.ndarray:
    """(N, 3): R = I − 2 (N·I) N, the mirror image of the incident direction I (eye → surface) about the unit N."""
    i, n = _f32(I), _f32(N)
    return i - 2.0 * np.sum(n * i, axis=1, keepdims=True) * n


REFLECT_NEG = ("R points back the wrong way: R = I − 2(N·I)N reflects I itself, the direction from the eye to "
               "the surface; reflecting −I (towards the eye), or 2(N·I)N − I, gives −R")
REFLECT_TWO = "the factor 2 is missing: R = I − 2(N·I)N (I − (N·I)N only removes I's normal part: it grazes)"
REFLECT_SIGN = "the sign of the normal term: R = I − 2(N·I)N; I + 2(N·I)N doubles the normal part instead"
REFLECT = "R = I − 2(N·I)N, with I from the eye to the surface and N of unit length"


def expect_reflect_dir(I, N) -> Expectation:
    """Each component within 16 float32 ulps of |I|·max(1, |N|²) (a dot product, a product, a subtraction)."""
    i, n = _f32(I), _f32(N)
    value = reflect_dir(i, n)
    scale = np.linalg.norm(i, axis=1, keepdims=True) * np.maximum(1.0, np.sum(n * n, axis=1, keepdims=True))
    slack = np.broadcast_to(32 * EPS32 * scale, value.shape)
    exp = Expectation(value=value, low=value - slack, high=value + slack, components=("x", "y", "z"))
    d = np.sum(n * i, axis=1, keepdims=True) * n
    return with_mistakes(exp, [mistake(exp, REFLECT_NEG, -value), mistake(exp, REFLECT_TWO, i - d),
                               mistake(exp, REFLECT_SIGN, i + 2.0 * d)])


# --- cube_face_uv --------------------------------------------------------------------------------------------

def major_faces(R) -> np.ndarray:
    """(N, 6) bool: the faces R may select: the major axis's face, or each tied one (GL leaves ties to the
    implementation). Exact in float32: |r| is exact and so is comparing two floats."""
    r = _f32(R)
    a = np.abs(r)
    top = a.max(axis=1, keepdims=True)
    out = np.zeros((len(r), 6), dtype=bool)
    for f, (axis, sign, _, _) in enumerate(TABLE):
        out[:, f] = (a[:, axis] == top[:, 0]) & (np.sign(r[:, axis]) == sign)
    return out


def face_st(R, face: np.ndarray) -> np.ndarray:
    """(N, 2): (s, t) of direction R on the given face (table 8.19), s = (s_c/|m_a| + 1)/2, t likewise."""
    r = _f32(R)
    out = np.zeros((len(r), 2))
    for f, (axis, _, (sa, ss), (ta, ts)) in enumerate(TABLE):
        k = face == f
        ma = np.abs(r[k, axis])
        out[k, 0] = 0.5 * (ss * r[k, sa] / ma + 1.0)
        out[k, 1] = 0.5 * (ts * r[k, ta] / ma + 1.0)
    return out


def tied_face(R, pick: int = 0) -> np.ndarray:
    """(N,) the pick-th of the faces R may select, in GL's order and cyclically (the major axis's face where there
    is no tie; at an edge pick 0 and 1 are its two faces, at a corner 0, 1 and 2 its three)."""
    faces = major_faces(R)
    order = np.argsort(~faces, axis=1, kind="stable")  # the allowed faces first, in GL's order
    return order[np.arange(len(faces)), pick % faces.sum(axis=1)]


def cube_face_uv(R, pick: int = 0) -> np.ndarray:
    """(N, 3): (face, s, t) on the pick-th of the faces R may select (pick 0: x before y before z at a tie)."""
    face = tied_face(R, pick)
    return np.column_stack([face.astype(np.float64), face_st(R, face)])


def _face_name(f: int) -> str:
    return f"{FACES[f]} ({f})"


def _sc_text(f: int) -> str:
    _, _, (sa, ss), (ta, ts) = TABLE[f]
    sign = lambda s: "+" if s > 0 else "−"  # noqa: E731
    return f"s_c = {sign(ss)}r_{AXES[sa]}, t_c = {sign(ts)}r_{AXES[ta]}"


FACE_PAIRS = ("faces in the wrong order: GL's order is +X, −X, +Y, −Y, +Z, −Z (0 … 5), the sign of the major "
              "axis picks the even (+) or the odd (−) face of its pair")
FACE_POSITIVES = ("faces in the wrong order: +X, +Y, +Z, −X, −Y, −Z is not GL's; GL's is +X, −X, +Y, −Y, +Z, −Z "
                  "(0 … 5)")
ST_ALL = "s and t swapped on every face: s comes from s_c, t from t_c (table 8.19)"
NOT_DIVIDED = "s_c and t_c not divided by |m_a|: s = (s_c/|m_a| + 1)/2 projects R onto the face"
SIGNED_MA = "divided by m_a instead of |m_a|: on the −X, −Y and −Z faces m_a < 0 mirrors s and t"
TIE_FALLTHROUGH = ("a tie fell through to a face that is not tied: with a strict > in every comparison, x = y > z "
                   "picks the z face; use >= (any of the tied faces is right, but it must be one of them)")
NOT_HALVED = "(s_c/|m_a|) is in [−1, 1]: s = (s_c/|m_a| + 1)/2 maps it onto [0, 1]"
CUBE = "the major axis picks the face (+X, −X, +Y, −Y, +Z, −Z = 0 … 5); s = (s_c/|m_a| + 1)/2, t likewise (table 8.19)"


def _st_variant(r: np.ndarray, face: np.ndarray, f_only: int | None, how: str) -> np.ndarray:
    """(N, 2) (s, t) of a wrong formula on face `f_only` (all faces: None), right elsewhere."""
    st = face_st(r, face)
    s, t = st[:, 0], st[:, 1]
    on = np.ones(len(r), bool) if f_only is None else face == f_only
    if how == "swap":
        s, t = np.where(on, t, s), np.where(on, s, t)
    elif how == "mirror_s":
        s = np.where(on, 1.0 - s, s)
    elif how == "mirror_t":
        t = np.where(on, 1.0 - t, t)
    return np.column_stack([s, t])


def expect_cube_face_uv(R, pick: int = 0) -> Expectation:
    """The face exactly, (s, t) within float32 rounding of the division. Where the major axis is clear there is one
    face; at a tie (an edge, a corner) every tied face is right, each with its own (s, t): this expectation holds the
    pick-th (tied_face), and a test judges a tied row by the expectation of the face the hook chose
    (autograder/assignments/environment/checks.py), so that a face that is not a tied one fails there."""
    r = _f32(R)
    value = cube_face_uv(r, pick)
    face = value[:, 0].astype(int)
    sc_tc = 2.0 * value[:, 1:] - 1.0  # s_c/|m_a|, t_c/|m_a|
    _, lo, hi = tolerance_from_float32(lambda c: 0.5 * (c + 1.0), [sc_tc], rel=ST_REL, floor=ST_FLOOR, out_rel=0.0)
    n = len(r)
    exp = Expectation(value=value, low=np.column_stack([value[:, 0], lo]), high=np.column_stack([value[:, 0], hi]),
                      bounds=(np.zeros((n, 3)), np.tile([5.0, 1.0, 1.0], (n, 1))), components=FST)
    pairs = np.array([1, 0, 3, 2, 5, 4])[face]
    positives = np.array([0, 3, 1, 4, 2, 5])[face]  # GL face f written at its place in +X, +Y, +Z, −X, −Y, −Z
    ma_signed = r[np.arange(n), [TABLE[f][0] for f in face]]
    sgn = np.sign(ma_signed)[:, None]
    one_pair = [np.where(face // 2 == axis, pairs, face) for axis in range(3)]  # one axis's two faces swapped
    mistakes = [mistake(exp, FACE_PAIRS, np.column_stack([pairs, value[:, 1:]]), compared=[0]),
                *(mistake(exp, f"{FACE_PAIRS} (the ±{AXES[axis].upper()} faces are swapped here)",
                          np.column_stack([one_pair[axis], value[:, 1:]]), compared=[0]) for axis in range(3)),
                mistake(exp, FACE_POSITIVES, np.column_stack([positives, value[:, 1:]]), compared=[0]),
                mistake(exp, ST_ALL, np.column_stack([face, _st_variant(r, face, None, "swap")]), compared=[1, 2])]
    for f in range(6):
        mistakes.append(mistake(exp, f"s and t swapped on the {_face_name(f)} face: there {_sc_text(f)} "
                                     "(table 8.19)", np.column_stack([face, _st_variant(r, face, f, "swap")]),
                                compared=[1, 2]))
    for f in range(6):
        for how, c in (("mirror_s", "s"), ("mirror_t", "t")):
            mistakes.append(mistake(exp, f"{c} mirrored on the {_face_name(f)} face: there {_sc_text(f)} "
                                         "(table 8.19)", np.column_stack([face, _st_variant(r, face, f, how)]),
                                    compared=[1, 2]))
    a = np.abs(r)
    x_major, y_major = (a[:, 0] > a[:, 1]) & (a[:, 0] > a[:, 2]), (a[:, 1] > a[:, 0]) & (a[:, 1] > a[:, 2])
    strict = np.where(x_major, np.where(r[:, 0] >= 0, 0, 1), np.where(y_major, np.where(r[:, 1] >= 0, 2, 3),
                                                                    np.where(r[:, 2] >= 0, 4, 5)))
    with np.errstate(divide="ignore", invalid="ignore"):  # the fallen-through face's axis may be 0
        fallthrough = np.column_stack([strict, face_st(r, strict)])
    mistakes += [
        mistake(exp, TIE_FALLTHROUGH, fallthrough),
        mistake(exp, SIGNED_MA, np.column_stack([face, 0.5 * (sc_tc * sgn + 1.0)]), compared=[1, 2]),
        mistake(exp, NOT_DIVIDED, np.column_stack([face, 0.5 * (sc_tc * ma_signed[:, None] * sgn + 1.0)]),
                compared=[1, 2]),
        mistake(exp, NOT_HALVED, np.column_stack([face, sc_tc]), compared=[1, 2]),
    ]
    return with_mistakes(exp, mistakes)


def cube_classes(R) -> np.ndarray:
    """(N,) a class per row: the face, or "edge or corner" at a tie (partial credit by class)."""
    r = _f32(R)
    faces = major_faces(r)
    tie = faces.sum(axis=1) > 1
    names = np.array([f"face {f}" for f in FACES])[np.argmax(faces, axis=1)]
    return np.where(tie, "edge or corner", names)


# --- sphere_map_uv -------------------------------------------------------------------------------------------

RIM = TINY32  # r_x² + r_y² + (r_z + 1)² below this: R is (0, 0, −1) to float32 precision, m = 0 on the device


def _sphere(x, y, c):
    m = 2.0 * np.sqrt(x * x + y * y + c * c)
    safe = np.where(m > 0, m, 1.0)
    return np.stack([np.where(m > 0, x / safe + 0.5, 1.0), np.where(m > 0, y / safe + 0.5, 0.5)], axis=1)


def sphere_map_uv(R) -> np.ndarray:
    """(N, 2): m = 2√(r_x² + r_y² + (r_z + 1)²), s = r_x/m + ½, t = r_y/m + ½; (1, ½) where m = 0 (a rim point:
    every point of the rim |(s, t) − (½, ½)| = ½ is R = (0, 0, −1))."""
    r = _f32(R)
    return _sphere(r[:, 0], r[:, 1], r[:, 2] + 1.0)


SPHERE_NO_ONE = ("m without the + 1: m = 2√(r_x² + r_y² + (r_z + 1)²); with r_z² the map would be R's own x and y, "
                 "and the mirror ball's rim (R = (0, 0, −1)) would not be one point")
SPHERE_NO_TWO = "m without the factor 2: m = 2√(r_x² + r_y² + (r_z + 1)²), so that the map fits [0, 1]²"
SPHERE_NO_HALF = "s = r_x/m + ½: without the ½ the map is centred on (0, 0), not on (½, ½)"
SPHERE_GUARD = ("R = (0, 0, −1) makes m = 0: guard the division (return a rim point there, such as (1, ½)); 0/0 "
                "is NaN")
SPHERE_SWAPPED = "s and t swapped: s = r_x/m + ½ comes from r_x, t from r_y"
SPHERE = "m = 2√(r_x² + r_y² + (r_z + 1)²), s = r_x/m + ½, t = r_y/m + ½; a rim point where m = 0"


def expect_sphere_map_uv(R) -> Expectation:
    """(s, t) within float32 rounding (the squares, the sum, the root, the division: the inputs and r_z + 1
    perturbed); at R = (0, 0, −1) to float32 precision any finite (s, t) in [0, 1]² (the rim: every direction
    there is the same one)."""
    r = _f32(R)
    x, y, c = r[:, 0], r[:, 1], r[:, 2] + 1.0
    value, lo, hi = tolerance_from_float32(_sphere, [x, y, c], rel=ST_REL, floor=ST_FLOOR, out_rel=0.0)
    rim = x * x + y * y + c * c < RIM
    n = len(r)
    exp = Expectation(value=value, low=lo, high=hi, free=np.repeat(rim[:, None], 2, axis=1),
                      bounds=(np.zeros((n, 2)), np.ones((n, 2))), components=("s", "t"))
    m1 = 2.0 * np.sqrt(x * x + y * y + r[:, 2] ** 2)  # > 0: R is nonzero
    m = np.where(rim, 1.0, 2.0 * np.sqrt(x * x + y * y + c * c))  # the wrong formulas: right on the rim
    with np.errstate(invalid="ignore", divide="ignore"):  # r/0 on the rim: ±inf, or NaN where r_x or r_y is 0
        unguarded = np.where(rim[:, None], np.column_stack([x, y]) / 0.0 + 0.5, value)
    return with_mistakes(exp, [
        mistake(exp, SPHERE_GUARD, unguarded), mistake(exp, SPHERE_NO_ONE, np.column_stack([x / m1, y / m1]) + 0.5),
        mistake(exp, SPHERE_NO_TWO, np.column_stack([x, y]) * 2.0 / m[:, None] + 0.5),
        mistake(exp, SPHERE_NO_HALF, np.column_stack([x, y]) / m[:, None]),
        mistake(exp, SPHERE_SWAPPED, value[:, ::-1])])


def sphere_classes(R) -> np.ndarray:
    r = _f32(R)
    return np.where(r[:, 2] > 0.5, "front (r_z > ½)", np.where(r[:, 2] > -0.9, "side", "back, near the rim"))


# --- the lookups ---------------------------------------------------------------------------------------------

def strip_face(strip: np.ndarray, face: int) -> np.ndarray:
    """Face `face` of the six faces' strip (6w, w, 4) in GL's layout (row 0 = t = 0): rows [face·w, (face+1)·w)."""
    w = strip.shape[1]
    return strip[face * w:(face + 1) * w]


def _cube_lookup(strip: np.ndarray, face: np.ndarray, st: np.ndarray) -> np.ndarray:
    """GL's LINEAR inside each face at st, CLAMP_TO_EDGE per face (environment_support.glsl's texgl_cube_face)."""
    out = np.zeros((len(st), 4))
    for f in range(6):
        k = face == f
        if k.any():
            out[k] = sample_bilinear(strip_face(strip, f).astype(np.float64), st[k], 1)
    return out


def sample_cube(strip: np.ndarray, R) -> np.ndarray:
    """(N, 4): the faces' strip at cube_face_uv(R)."""
    fst = cube_face_uv(R)
    return _cube_lookup(strip, fst[:, 0].astype(int), fst[:, 1:])


LOOKUP_ST = "s and t swapped in the lookup: cube_face_uv returns (face, s, t), in that order"
LOOKUP_FACE = "the face index is not used: texgl_cube_face reads the face that cube_face_uv gives"
LOOKUP_XY = "(face, s) passed as st: cube_face_uv returns (face, s, t), the face first"
LOOKUP = "cube_face_uv gives the face and (s, t); texgl_cube_face reads that face there"


def _range(image: np.ndarray, n: int) -> np.ndarray:
    return np.full((n, 4), float(np.ptp(image)) or 1.0)


def expect_sample_cube(strip: np.ndarray, R, tol: float = SAMPLER_TOL) -> Expectation:
    """Within `tol` of the image's range, widened by the spread of the lookup over R perturbed by float32 rounding
    (the face's (s, t) error moves the bilinear result by its slope); free at a tie (either face is right)."""
    r = _f32(R)
    strip = np.asarray(strip, np.float64)
    tie = major_faces(r).sum(axis=1) > 1
    value, lo, hi = tolerance_from_float32(lambda x, y, z: sample_cube(strip, np.column_stack([x, y, z])),
                                           [r[:, 0], r[:, 1], r[:, 2]], rel=ST_REL, floor=0.0, out_rel=0.0)
    slack = tol * _range(strip, len(r))
    exp = Expectation(value=value, low=lo - slack, high=hi + slack, free=np.repeat(tie[:, None], 4, axis=1),
                      components=("r", "g", "b", "a"))
    fst = cube_face_uv(r)
    face = fst[:, 0].astype(int)
    return with_mistakes(exp, [
        mistake(exp, LOOKUP_ST, _cube_lookup(strip, face, fst[:, :0:-1])),
        mistake(exp, LOOKUP_FACE, _cube_lookup(strip, np.zeros_like(face), fst[:, 1:])),
        mistake(exp, LOOKUP_XY, _cube_lookup(strip, np.zeros_like(face), fst[:, :2] / [6.0, 1.0]))])


SPHERE_LOOKUP = "sphere_map_uv gives (s, t); GL's texture() reads the sphere map there"


def sample_sphere_map(image: np.ndarray, R) -> np.ndarray:
    """(N, 4): GL's LINEAR in the sphere map at sphere_map_uv(R), REPEAT as the probe's sampler (the rim is
    inside [0, 1]²: only its four outermost points reach the border texels)."""
    return sample_bilinear(np.asarray(image, np.float64), sphere_map_uv(R), 0)


def expect_sample_sphere_map(image: np.ndarray, R, tol: float = SAMPLER_TOL) -> Expectation:
    r = _f32(R)
    image = np.asarray(image, np.float64)
    value, lo, hi = tolerance_from_float32(lambda x, y, z: sample_sphere_map(image, np.column_stack([x, y, z])),
                                           [r[:, 0], r[:, 1], r[:, 2]], rel=ST_REL, floor=0.0, out_rel=0.0)
    x, y, c = r[:, 0], r[:, 1], r[:, 2] + 1.0
    rim = x * x + y * y + c * c < RIM
    slack = tol * _range(image, len(r))
    exp = Expectation(value=value, low=lo - slack, high=hi + slack, free=np.repeat(rim[:, None], 4, axis=1),
                      components=("r", "g", "b", "a"))
    st = sphere_map_uv(r)
    return with_mistakes(exp, [mistake(exp, SPHERE_SWAPPED, sample_bilinear(image, st[:, ::-1], 0))])
