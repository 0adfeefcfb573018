"""Oracles for 02_reconstruction: reading a texture between its texels, in float64 (slides "Bilinéaire" and
"Hermite"; OpenGL 4.6 §8.14.2 for where texel centres are and how indices wrap).

An image here is in GL's layout: (H, W, 4), row 0 at t = 0 (the bottom of the picture). In texel units
u = s·W, v = t·H; texel (i, j) covers [i, i+1] × [j, j+1], its centre at (i + ½, j + ½).
Wrap modes: "repeat" (GL_REPEAT: i mod n, the positive modulo) and "clamp" (GL_CLAMP_TO_EDGE), or their
numbers 0 and 1 (framework.hookspec.WRAP_MODES).
"""

from __future__ import annotations

import numpy as np

from framework.hookspec import WRAP_MODES
from framework.oracles.expect import EPS32, Expectation

REL_ST = 4 * EPS32  # st·n and then − ½: two roundings of u


def _mode(mode, n: int) -> np.ndarray:
    """(N,) bool: True where the wrap mode is clamp."""
    if isinstance(mode, str):
        if mode not in WRAP_MODES:
            raise ValueError(f"wrap mode {mode!r}: allowed are {', '.join(WRAP_MODES)}")
        mode = WRAP_MODES[mode]
    m = np.broadcast_to(np.asarray(mode).reshape(-1) if np.ndim(mode) else np.asarray(mode), (n,))
    return m.astype(np.int64) == WRAP_MODES["clamp"]


def wrap_texel(i, n, mode) -> np.ndarray:
    """(N, 2) int64: REPEAT: i mod n with the floor-based (positive) modulo, −1 → n − 1 (GL 4.6 §8.14.2,
    "(i mod size)"); CLAMP_TO_EDGE: i clamped to [0, n − 1]. i, n: (N, 2); mode: one, or (N,)."""
    i = np.asarray(i, dtype=np.int64).reshape(len(i), -1)[:, :2]
    n = np.broadcast_to(np.asarray(n, dtype=np.int64).reshape(-1, 2), i.shape)
    clamp = _mode(mode, len(i))[:, None]
    return np.where(clamp, np.clip(i, 0, n - 1), np.mod(i, n))  # numpy's integer % follows n's sign


def _fetch(image, i, j, clamp):
    """Texels (N, 4) at integer (i, j), wrapped."""
    h, w = image.shape[:2]
    n = np.array([w, h])
    ij = np.stack([i, j], axis=1).astype(np.int64)
    ij = np.where(clamp[:, None], np.clip(ij, 0, n - 1), np.mod(ij, n))
    return image[ij[:, 1], ij[:, 0]]


def _texel_coords(image, st):
    h, w = image.shape[:2]
    st = np.asarray(st, dtype=np.float64).reshape(len(st), -1)
    return st[:, 0] * w, st[:, 1] * h


def sample_nearest(image, st, wrap) -> np.ndarray:
    """(N, 4): GL_NEAREST, the texel containing (u, v): (⌊u⌋, ⌊v⌋), wrapped (GL 4.6 eq. 8.10)."""
    image = np.asarray(image, dtype=np.float64)
    u, v = _texel_coords(image, st)
    return _fetch(image, np.floor(u), np.floor(v), _mode(wrap, len(u)))


def _blend(image, st, wrap, ease):
    image = np.asarray(image, dtype=np.float64)
    u, v = _texel_coords(image, st)
    clamp = _mode(wrap, len(u))
    # GL: i0 = ⌊u − ½⌋, α = frac(u − ½): the weight measured from the texel centre (the slides' u' measures
    # from the corner, u' = u·s·n_x − ⌊u·s·n_x⌋, which is the same with the half-texel shift)
    i0, j0 = np.floor(u - 0.5), np.floor(v - 0.5)
    a, b = ease(u - 0.5 - i0), ease(v - 0.5 - j0)
    a, b = a[:, None], b[:, None]
    c00, c10 = _fetch(image, i0, j0, clamp), _fetch(image, i0 + 1, j0, clamp)
    c01, c11 = _fetch(image, i0, j0 + 1, clamp), _fetch(image, i0 + 1, j0 + 1, clamp)
    # slide "Bilinéaire": c = (1−u')(1−v') c_ij + u'(1−v') c_(i+1)j + (1−u')v' c_i(j+1) + u'v' c_(i+1)(j+1)
    return (1 - a) * (1 - b) * c00 + a * (1 - b) * c10 + (1 - a) * b * c01 + a * b * c11


def sample_bilinear(image, st, wrap) -> np.ndarray:
    """(N, 4): GL_LINEAR (GL 4.6 eq. 8.11), the slide "Bilinéaire" with texel centres at half integers."""
    return _blend(image, st, wrap, lambda a: a)


def hermite(a):
    """Slide "Hermite": u'' = 3u'² − 2u'³."""
    return 3.0 * a * a - 2.0 * a * a * a


def sample_hermite(image, st, wrap) -> np.ndarray:
    """(N, 4): the bilinear weights eased by u'' = 3u'² − 2u'³ (and v'')."""
    return _blend(image, st, wrap, hermite)


# --- expectations -------------------------------------------------------------------------------------

def _f32(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def _colour_floor(image) -> float:
    """Blending four float32 texels with float32 weights: a few ulps of the texels' magnitude."""
    return 1e-5 * max(1.0, float(np.max(np.abs(image))) if np.size(image) else 1.0)


def expect_wrap_texel(i, n, mode) -> Expectation:
    """Exact; the index must be valid (0 ≤ i ≤ n − 1)."""
    i = np.asarray(i, dtype=np.float64).reshape(len(i), -1)[:, :2]
    n = np.broadcast_to(np.asarray(n, dtype=np.float64).reshape(-1, 2), i.shape)
    value = wrap_texel(i, n, np.asarray(mode).reshape(-1)[: len(i)] if np.ndim(mode) else mode).astype(np.float64)
    return Expectation(value=value, low=value, high=value, bounds=(np.zeros_like(n), n - 1))


def _candidates(x, rel):
    """(N, 5) texel-space coordinates that bound a piecewise-multilinear lookup over x's float32 rounding
    interval [x − rel·|x|, x + rel·|x|]: its ends and the texel centres (half integers) inside it (clipped to
    it, so duplicates where there are fewer). Bilinear is multilinear between centres and Hermite monotone
    in each weight, so their extremes over the interval lie on these; nearest is constant between integers,
    so its two sides are the ends."""
    slack = rel * np.abs(x) + 1e-30
    lo, hi = x - slack, x + slack
    first = np.floor(lo - 0.5) + 0.5
    centres = [np.clip(first + k, lo, hi) for k in (1, 2, 3)]
    return np.stack([lo, hi, *centres], axis=1), (hi - lo) > 2.0


def _expect_sampled(f, image, st, wrap) -> Expectation:
    image = _f32(image)
    h, w = image.shape[:2]
    st = _f32(st).reshape(len(st), -1)[:, :2]
    value = f(image, st, wrap)
    cu, wide_u = _candidates(st[:, 0] * w, REL_ST)
    cv, wide_v = _candidates(st[:, 1] * h, REL_ST)
    low, high = value.copy(), value.copy()
    for a in range(cu.shape[1]):
        for b in range(cv.shape[1]):
            g = f(image, np.stack([cu[:, a] / w, cv[:, b] / h], axis=1), wrap)
            low, high = np.minimum(low, g), np.maximum(high, g)
    wide = (wide_u | wide_v)[:, None]  # rounding spans more than two texels: any texel value (≥ 4e6 texels)
    low = np.where(wide, image.reshape(-1, 4).min(axis=0), low)
    high = np.where(wide, image.reshape(-1, 4).max(axis=0), high)
    floor = _colour_floor(image)
    return Expectation(value=value, low=low - floor, high=high + floor)


def expect_sample_nearest(image, st, wrap) -> Expectation:
    """At a texel boundary (u or v within float32 rounding of an integer) either texel is legal: the interval
    spans both (component-wise)."""
    return _expect_sampled(sample_nearest, image, st, wrap)


def expect_sample_bilinear(image, st, wrap) -> Expectation:
    """Within the spread of the exact formula over float32 rounding of st·n (which moves the weights by
    ≈ ulp(u), more at large coordinates), plus a floor for the float32 blend."""
    return _expect_sampled(sample_bilinear, image, st, wrap)


def expect_sample_hermite(image, st, wrap) -> Expectation:
    return _expect_sampled(sample_hermite, image, st, wrap)
