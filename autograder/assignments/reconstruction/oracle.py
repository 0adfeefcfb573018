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
from framework.oracles.expect import EPS32, Expectation, mistake, unsigned_rem, with_mistakes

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


def _fetch(image, i, j, clamp, wrapped: bool = True, repeat=np.mod):
    """Texels (N, 4) at integer (i, j), wrapped (`repeat`: a mistake's modulo in place of the positive one);
    not wrapped (a mistake), texels outside the texture read as 0, which is what texelFetch returns out of
    range under robust access (llvmpipe)."""
    h, w = image.shape[:2]
    n = np.array([w, h])
    ij = np.stack([i, j], axis=1).astype(np.int64)
    if repeat is not np.mod:
        ij = np.where(clamp[:, None], ij, repeat(ij, n)).astype(np.int64)
        clamp = np.ones_like(clamp)  # what is left outside reads as 0 below
        wrapped = False
    if not wrapped:
        inside = ((ij >= 0) & (ij < n)).all(axis=1)[:, None]
        return np.where(inside, image[np.clip(ij[:, 1], 0, h - 1), np.clip(ij[:, 0], 0, w - 1)], 0.0)
    ij = np.where(clamp[:, None], np.clip(ij, 0, n - 1), np.mod(ij, n))
    return image[ij[:, 1], ij[:, 0]]


def _texel_coords(image, st):
    h, w = image.shape[:2]
    st = np.asarray(st, dtype=np.float64).reshape(len(st), -1)
    return st[:, 0] * w, st[:, 1] * h


def _nearest(image, st, wrap, index=np.floor, wrapped: bool = True, flip: bool = False,
             repeat=np.mod) -> np.ndarray:
    """GL_NEAREST, and the mistakes' variants: another `index` than ⌊·⌋, no wrap, rows flipped, another
    modulo."""
    image = np.asarray(image, dtype=np.float64)
    u, v = _texel_coords(image, st)
    j = index(v)
    return _fetch(image, index(u), image.shape[0] - 1 - j if flip else j, _mode(wrap, len(u)), wrapped, repeat)


def sample_nearest(image, st, wrap) -> np.ndarray:
    """(N, 4): GL_NEAREST, the texel containing (u, v): (⌊u⌋, ⌊v⌋), wrapped (GL 4.6 eq. 8.10)."""
    return _nearest(image, st, wrap)


def _linear(a):
    return a


def _blend(image, st, wrap, ease, ease_v=None, shift: float = 0.5, corner_weight: bool = False,
           wrapped: bool = True, swap_weights: bool = False, index=np.floor, repeat=np.mod):
    """The four texels around st, blended by the weights eased by `ease` (`ease_v` along v, if another).
    `shift`, `corner_weight`, `wrapped`, `swap_weights`, `index`: the mistakes' variants (no −½; α = frac u
    from the texel's corner; texels not wrapped; α used along v and β along u; i0 by another rounding;
    another modulo)."""
    image = np.asarray(image, dtype=np.float64)
    u, v = _texel_coords(image, st)
    clamp = _mode(wrap, len(u))
    # GL: i0 = ⌊u − ½⌋, α = frac(u − ½): the weight measured from the texel centre (the slides' weight measures
    # from the corner, frac(u·s·n_x), which is the same with the half-texel shift)
    i0, j0 = index(u - shift), index(v - shift)
    a, b = (u - np.floor(u), v - np.floor(v)) if corner_weight else (u - shift - i0, v - shift - j0)
    if swap_weights:
        a, b = b, a
    a, b = ease(a)[:, None], (ease_v or ease)(b)[:, None]
    c00, c10 = _fetch(image, i0, j0, clamp, wrapped, repeat), _fetch(image, i0 + 1, j0, clamp, wrapped, repeat)
    c01, c11 = (_fetch(image, i0, j0 + 1, clamp, wrapped, repeat),
                _fetch(image, i0 + 1, j0 + 1, clamp, wrapped, repeat))
    # slide "Bilinéaire": c = (1−u')(1−v') c_ij + u'(1−v') c_(i+1)j + (1−u')v' c_i(j+1) + u'v' c_(i+1)(j+1)
    return (1 - a) * (1 - b) * c00 + a * (1 - b) * c10 + (1 - a) * b * c01 + a * b * c11


def sample_bilinear(image, st, wrap) -> np.ndarray:
    """(N, 4): GL_LINEAR (GL 4.6 eq. 8.11), the slide "Bilinéaire" with texel centres at half integers."""
    return _blend(image, st, wrap, _linear)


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
    mode = np.asarray(mode).reshape(-1)[: len(i)] if np.ndim(mode) else mode
    value = wrap_texel(i, n, mode).astype(np.float64)
    exp = Expectation(value=value, low=value, high=value, bounds=(np.zeros_like(n), n - 1), components=("i", "j"))
    return with_mistakes(exp, _wrap_mistakes(exp, i, n, _mode(mode, len(i))[:, None]))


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


def _expect_sampled(f, image, st, wrap, mistakes) -> Expectation:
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
    exp = Expectation(value=value, low=low - floor, high=high + floor, components=RGBA)
    clamp = _mode(wrap, len(st))
    other = np.where(clamp, WRAP_MODES["repeat"], WRAP_MODES["clamp"])  # the other wrap mode, per row
    return with_mistakes(exp, [mistake(exp, hint, wrong) for hint, wrong in mistakes(image, st, wrap, other)])


def expect_sample_nearest(image, st, wrap) -> Expectation:
    """At a texel boundary (u or v within float32 rounding of an integer) either texel is legal: the interval
    spans both (component-wise)."""
    return _expect_sampled(sample_nearest, image, st, wrap, _nearest_mistakes)


def expect_sample_bilinear(image, st, wrap) -> Expectation:
    """Within the spread of the exact formula over float32 rounding of st·n (which moves the weights by
    ≈ ulp(u), more at large coordinates), plus a floor for the float32 blend."""
    return _expect_sampled(sample_bilinear, image, st, wrap, _bilinear_mistakes)


def expect_sample_hermite(image, st, wrap) -> Expectation:
    return _expect_sampled(sample_hermite, image, st, wrap, _hermite_mistakes)


# --- mistakes: the wrong formulas students write, on the same inputs (the judge names the one an output matches)

RGBA = ("r", "g", "b", "a")
W_REM = "repeat: a positive modulo, −1 → n − 1: the integer % is undefined for negative operands"
W_PLUS_N = "repeat: (i + n) % n is positive only for i ≥ −n: use a positive modulo, −1 → n − 1 and −n − 1 → n − 1"
W_ABS = "repeat: |i| mod n mirrors negative indices; the positive modulo gives −1 → n − 1"
W_SWAPPED = "the wrap modes are swapped: WRAP_REPEAT is i mod n, WRAP_CLAMP clamps"
W_CLAMP_REPEATS = "clamp: i clamped to [0, n − 1] (WRAP_CLAMP repeats here)"
W_REPEAT_CLAMPS = "repeat: i mod n (WRAP_REPEAT clamps here)"
W_CLAMP_N = "clamp: i clamped to [0, n − 1], not [0, n] (n is one past the last texel)"
W_CLAMP_LOW = "clamp: i clamped to [0, n − 1] (the lower bound is missing: negative indices stay negative)"
N_TRUNC = "int() truncates towards 0: the texel containing a negative u is ⌊u⌋ (floor first, then convert)"
W_NONE = "the index is not wrapped: repeat takes i mod n, clamp clamps to [0, n − 1]"
N_ROUND = "the texel containing (u, v) = st·n is (⌊u⌋, ⌊v⌋), not round(u): texel i covers [i, i + 1]"
N_HALF = "nearest takes (⌊u⌋, ⌊v⌋), with no −½ (the −½ is bilinear's, to reach the texel centres)"
N_FLIPPED = "the rows are flipped: row j = 0 is t = 0, the texture's bottom row, no 1 − t"
S_UNWRAPPED = ("texels outside the texture are read without wrap_texel (texelFetch returns 0 there): wrap every "
               "index with the scene's mode")
S_REPEAT = ("repeat: wrap_texel's modulo is wrong for negative indices (the integer % or C's fmod): a positive "
            "modulo, −1 → n − 1 (test_wrap_texel says more)")
S_WRAP_SWAPPED = ("the wrap mode is the wrong one: 0 is WRAP_REPEAT, 1 is WRAP_CLAMP (in wrap_texel, or in the mode "
                  "passed to it)")
HALF = "texel centres are at half integers: i0 = ⌊u − ½⌋, α = frac(u − ½) (GL's bilinear, not the slides' corner)"
B_CORNER = ("α measured from the texel's corner (the slides' frac u) with i0 = ⌊u − ½⌋: GL measures it from the "
            "centre, α = frac(u − ½)")
B_SWAPPED = "α and β swapped: α = frac(u − ½) weighs along u (c_ij → c_(i+1)j), β along v"
B_REVERSED = "the weights are reversed: c_ij gets (1 − α)(1 − β), c_(i+1)j gets α(1 − β)"
H_NOT_EASED = "Hermite eases the bilinear weights: α'' = 3α² − 2α³ (and β''); these are bilinear's"
H_SIGN = "Hermite eases by α'' = 3α² − 2α³, not 2α³ − 3α² (the weights went negative)"
H_ONE_AXIS = "Hermite eases both weights: α'' = 3α² − 2α³ and β'' = 3β² − 2β³ (only one is eased here)"


def _wrap_mistakes(exp: Expectation, i, n, clamp) -> tuple:
    repeat, clamped = np.mod(i, n), np.clip(i, 0, n - 1)

    def repeat_by(r):  # a wrong repeat, clamp right
        return np.where(clamp, clamped, r)
    return (mistake(exp, W_REM, repeat_by(np.fmod(i, n))), mistake(exp, W_REM, repeat_by(unsigned_rem(i, n))),
            mistake(exp, W_PLUS_N, repeat_by(np.fmod(i + n, n))),
            mistake(exp, W_PLUS_N, repeat_by(unsigned_rem(i + n, n))),
            mistake(exp, W_ABS, repeat_by(np.mod(np.abs(i), n))),
            mistake(exp, W_SWAPPED, np.where(clamp, repeat, clamped)),
            mistake(exp, W_CLAMP_REPEATS, repeat), mistake(exp, W_REPEAT_CLAMPS, clamped),
            mistake(exp, W_CLAMP_N, np.where(clamp, np.clip(i, 0, n), repeat)),
            mistake(exp, W_CLAMP_LOW, np.where(clamp, np.minimum(i, n - 1), repeat)), mistake(exp, W_NONE, i))


def _nearest_mistakes(image, st, wrap, other) -> list[tuple[str, np.ndarray]]:
    return [(N_ROUND, _nearest(image, st, wrap, index=np.round)),
            (N_TRUNC, _nearest(image, st, wrap, index=np.trunc)),
            (N_HALF, _nearest(image, st, wrap, index=lambda x: np.floor(x - 0.5))),
            (N_FLIPPED, _nearest(image, st, wrap, flip=True)),
            (S_WRAP_SWAPPED, _nearest(image, st, other)),
            (S_REPEAT, _nearest(image, st, wrap, repeat=unsigned_rem)),
            (S_REPEAT, _nearest(image, st, wrap, repeat=np.fmod)),
            (S_UNWRAPPED, _nearest(image, st, wrap, wrapped=False))]


def _wrapped_first(st, wrap) -> np.ndarray:
    """st as a blend that wraps st before scaling sees it (the solution does, as GL does): REPEAT mod 1, CLAMP
    bounded to [−1, 2]; the same texels and weights, so a mistake after that step shows on these."""
    st = np.asarray(st, np.float64)
    return np.where(_mode(wrap, len(st))[:, None], np.clip(st, -1.0, 2.0), np.mod(st, 1.0))


def _blend_mistakes(image, st, wrap, other, ease) -> list[tuple[str, np.ndarray]]:
    return [(HALF, _blend(image, st, wrap, ease, shift=0.0)),
            (B_CORNER, _blend(image, st, wrap, ease, corner_weight=True)),
            (N_TRUNC, _blend(image, st, wrap, ease, index=np.trunc)),
            (B_SWAPPED, _blend(image, st, wrap, ease, swap_weights=True)),
            (B_REVERSED, _blend(image, st, wrap, lambda a: 1.0 - ease(a))),
            (S_WRAP_SWAPPED, _blend(image, st, other, ease)),
            (S_REPEAT, _blend(image, st, wrap, ease, repeat=unsigned_rem)),
            (S_REPEAT, _blend(image, st, wrap, ease, repeat=np.fmod)),
            (S_UNWRAPPED, _blend(image, st, wrap, ease, wrapped=False)),
            (S_UNWRAPPED, _blend(image, _wrapped_first(st, wrap), wrap, ease, wrapped=False))]


def _bilinear_mistakes(image, st, wrap, other) -> list[tuple[str, np.ndarray]]:
    return _blend_mistakes(image, st, wrap, other, _linear)


def _hermite_mistakes(image, st, wrap, other) -> list[tuple[str, np.ndarray]]:
    return [(H_NOT_EASED, _blend(image, st, wrap, _linear)),
            (H_SIGN, _blend(image, st, wrap, lambda a: -hermite(a))),
            (H_ONE_AXIS, _blend(image, st, wrap, hermite, ease_v=_linear)),
            (H_ONE_AXIS, _blend(image, st, wrap, _linear, ease_v=hermite))] + \
        _blend_mistakes(image, st, wrap, other, hermite)
