"""Float64 oracles for 03_prefiltering, written from the slides and the GL spec (§8.14), independently of the
solutions: the pyramid by prefix integrals, level selection with dEQP's legal bounds, the samplers, and the
summed-area table; plus the usual mistakes' outputs on the same inputs, which the judge matches to name one.

Images are (H, W, C) in GL's layout (row 0 = t = 0).
"""

from __future__ import annotations

import math

import numpy as np

from framework.oracles.expect import EPS32, Expectation, Mistake

def _t(v, digits: int) -> str:
    """A vector for messages: (0.805, -0.087)."""
    return "(" + ", ".join(f"{float(x):.{digits}g}" if digits else str(int(x)) for x in np.ravel(v)) + ")"


# --- precomputation -----------------------------------------------------------------------------------


def box_reduce(a: np.ndarray, axis: int) -> np.ndarray:
    """n → max(1, ⌊n/2⌋) along `axis`: child i is the mean of the piecewise-constant parent over
    [i·n/m, (i+1)·n/m], from the parent's prefix integral F (F(x) = ∫₀ˣ, linear between texel edges)."""
    a = np.moveaxis(np.asarray(a, dtype=np.float64), axis, 0)
    n = a.shape[0]
    m = max(1, n // 2)
    edges = np.concatenate([np.zeros((1,) + a.shape[1:]), np.cumsum(a, axis=0)])  # F at x = 0..n

    def integral(x: np.ndarray) -> np.ndarray:
        k = np.minimum(np.floor(x).astype(int), n - 1)
        f = (x - k).reshape((-1,) + (1,) * (a.ndim - 1))
        return edges[k] + f * a[k]

    x = np.arange(m + 1) * (n / m)
    x[-1] = n
    out = (integral(x[1:]) - integral(x[:-1])) / (n / m)
    return np.moveaxis(out, 0, axis)


def mip_pyramid(image: np.ndarray) -> list[np.ndarray]:
    levels = [np.asarray(image, dtype=np.float64)]
    while max(levels[-1].shape[:2]) > 1:  # until 1×1
        levels.append(box_reduce(box_reduce(levels[-1], 0), 1))
    return levels


def rip_map(image: np.ndarray) -> list[list[np.ndarray]]:
    h, w = image.shape[:2]
    out = []
    for j in range(int(math.log2(h)) + 1 if h > 0 else 1):
        row = []
        for i in range(int(math.log2(w)) + 1):
            a = np.asarray(image, dtype=np.float64)
            for _ in range(i):
                a = box_reduce(a, 1)
            for _ in range(j):
                a = box_reduce(a, 0)
            row.append(a)
        out.append(row)
    return out


def box_average(image: np.ndarray, lo: tuple[int, int], hi: tuple[int, int]) -> np.ndarray:
    """The exact float64 average of texels [x0, x1) × [y0, y1) (lo = (x0, y0), hi = (x1, y1))."""
    (x0, y0), (x1, y1) = lo, hi
    return np.asarray(image[y0:y1, x0:x1], dtype=np.float64).mean(axis=(0, 1))


def sat_lookup(table: np.ndarray, scale: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """What the GL device computes from build_sat's integer table (H+1, W+1, c) of 64-bit words: the four-corner
    sum (S[y1,x1] + S[y0,x0]) − (S[y0,x1] + S[y1,x0]) exact modulo 2⁶⁴ (as sat_box's carries do), read as a
    signed integer, converted to float32 as texgl_int64_to_float does (|value|'s high and low words each rounded,
    then their sum), then / scale / area in float32. lo, hi: (N, 2) ints. Returns (N, c) float32."""
    t = np.asarray(table).astype(np.uint64, copy=False)
    x0, y0, x1, y1 = lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]
    with np.errstate(over="ignore"):
        s = ((t[y1, x1] + t[y0, x0]) - (t[y0, x1] + t[y1, x0])).view(np.int64)  # wraps around: exact mod 2⁶⁴
    negative = s < 0
    mag = np.where(negative, (~s.view(np.uint64)) + np.uint64(1), s.view(np.uint64))  # |s|, as uint64
    hi_word = (mag >> np.uint64(32)).astype(np.float32)
    lo_word = (mag & np.uint64(0xFFFFFFFF)).astype(np.float32)
    f = hi_word * np.float32(4294967296.0) + lo_word
    f = np.where(negative, -f, f)
    area = ((x1 - x0) * (y1 - y0)).astype(np.float32)[:, None]
    return f / np.asarray(scale, np.float32) / area


def float_sat_lookup(table: np.ndarray, offset: np.ndarray, lo: np.ndarray, hi: np.ndarray,
                     dtype=np.float32) -> np.ndarray:
    """A float table's lookup (the naive table, or one with an offset subtracted): (S[y1,x1] − S[y0,x1] − S[y1,x0]
    + S[y0,x0]) / area + offset, in `dtype` arithmetic, left to right. lo, hi: (N, 2) ints."""
    t = table.astype(dtype, copy=False)
    x0, y0, x1, y1 = lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]
    s = t[y1, x1] - t[y0, x1] - t[y1, x0] + t[y0, x0]
    area = ((x1 - x0) * (y1 - y0)).astype(dtype)[:, None]
    return s / area + np.asarray(offset, dtype=dtype)


# --- level selection (GL 4.6 §8.14.1; dEQP's bounds) ---------------------------------------------------


def _texel_derivatives(dx: np.ndarray, dy: np.ndarray, size: np.ndarray):
    dx = np.asarray(dx, np.float64) * size
    dy = np.asarray(dy, np.float64) * size
    return dx, dy


def mip_lambda(dx, dy, size, bias, max_level) -> np.ndarray:
    """λ = clamp(log2 ρ + bias, 0, max_level), ρ = max(|(u_x, v_x)|, |(u_y, v_y)|); NaN → max_level."""
    dx, dy = _texel_derivatives(dx, dy, size)
    with np.errstate(all="ignore"):
        rho = np.maximum(np.hypot(dx[:, 0], dx[:, 1]), np.hypot(dy[:, 0], dy[:, 1]))
        lam = np.log2(rho) + bias
    bad = np.isnan(lam)
    return np.where(bad, max_level, np.clip(np.nan_to_num(lam, nan=0.0, posinf=np.inf), 0.0, max_level))


def _level_bounds(dx, dy, size, bias, max_level, k: float = 1.0, shift: float = 0.0, lower: bool = True,
                  upper: bool = True, slack: float = 2e-3):
    """(value, low, high), each (N,): λ = k·log2 f + bias + shift over dEQP's legal f (max(m_u, m_v) … m_u + m_v),
    clamped below to 0 when `lower` and above to max_level when `upper`; NaN derivatives → max_level."""
    dx, dy = _texel_derivatives(dx, dy, size)
    n = len(dx)
    bias = np.broadcast_to(np.asarray(bias, np.float64), (n,))
    ml = np.broadcast_to(np.asarray(max_level, np.float64), (n,))
    with np.errstate(all="ignore"):
        mu = np.maximum(np.abs(dx[:, 0]), np.abs(dy[:, 0]))
        mv = np.maximum(np.abs(dx[:, 1]), np.abs(dy[:, 1]))
        rho = np.maximum(np.hypot(dx[:, 0], dx[:, 1]), np.hypot(dy[:, 0], dy[:, 1]))
        value = k * np.log2(rho) + bias + shift
        low = k * np.log2(np.maximum(mu, mv)) + bias + shift - slack
        high = k * np.log2(mu + mv) + bias + shift + slack
    nan = np.isnan(low) | np.isnan(high) | np.isnan(value)
    lo_c, hi_c = (0.0 if lower else -np.inf), np.where(upper, ml, np.inf)
    out = [np.where(nan, ml, np.clip(a, lo_c, hi_c)) for a in (value, low, high)]
    return tuple(out)


def mip_lambda_expectation(dx, dy, size, bias, max_level, slack: float = 2e-3) -> Expectation:
    """dEQP's legal interval: log2(max(m_u, m_v)) … log2(m_u + m_v) (+ bias, ± float slack), then clamped; with
    the usual mistakes' outputs on the same inputs (level_mistakes), for the judge to name."""
    value, low, high = _level_bounds(dx, dy, size, bias, max_level, slack=slack)
    value = mip_lambda(dx, dy, size, bias, max_level)
    return Expectation(value=value[:, None], low=low[:, None], high=high[:, None], components=("λ",),
                       mistakes=level_mistakes(dx, dy, size, bias, max_level, slack))


def _mistake(hint: str, value, low, high) -> Mistake:
    col = lambda a: np.asarray(a, np.float64).reshape(len(a), -1)  # noqa: E731
    return Mistake(hint=hint, value=col(value), low=col(low), high=col(high))


def _envelope(*bounds):
    """The union of several (value, low, high) as one interval per row (value from the first)."""
    return bounds[0][0], np.minimum.reduce([b[1] for b in bounds]), np.maximum.reduce([b[2] for b in bounds])


LEVEL_NAN_DROPPED = ("NaN derivatives must give max_level: test isnan on dst_dx and dst_dy first (GLSL's max() and "
                     "clamp() may drop a NaN operand, so it never reaches a later isnan)")


def level_mistakes(dx, dy, size, bias, max_level, slack: float = 2e-3) -> tuple[Mistake, ...]:
    """The usual wrong mip_level formulas, evaluated on the inputs (each over GL's legal f, as the right one):
    NaN out, no clamp (or half of it), NaN dropped by max(), log2 ρ², off by ±1, the bias not added."""
    dx, dy = np.asarray(dx, np.float64), np.asarray(dy, np.float64)
    n = len(dx)
    b = lambda **kw: _level_bounds(dx, dy, size, bias, max_level, slack=slack, **kw)  # noqa: E731
    # max() dropping a NaN: the NaN component (or the whole NaN vector, through length()) counts as 0;
    # a NaN λ clamped by llvmpipe's clamp() gives 0
    zero_c = lambda a: np.nan_to_num(a, nan=0.0, posinf=np.inf, neginf=-np.inf)  # noqa: E731
    zero_v = lambda a: np.where(np.isnan(a).any(axis=1, keepdims=True), 0.0, a)  # noqa: E731
    dropped = _envelope(*(_level_bounds(f(dx), f(dy), size, bias, max_level, slack=slack) for f in (zero_c, zero_v)))
    nan_in = np.isnan(dx).any(axis=1) | np.isnan(dy).any(axis=1)
    dropped = (np.where(nan_in, 0.0, dropped[0]), np.where(nan_in, 0.0, dropped[1]), dropped[2])
    nan = np.full(n, np.nan)
    return (
        _mistake("λ is NaN: give NaN derivatives a finite level (max_level), and clamp λ", nan, nan, nan),
        _mistake("λ is not clamped (log2 0 = −∞, log2 ∞ = ∞): the clamp is missing: clamp λ to [0, max_level]",
                 *b(lower=False, upper=False)),
        _mistake("λ below 0 is not clamped (magnification, zero derivatives: log2 0 = −∞): the clamp is missing "
                 "below 0", *b(lower=False)),
        _mistake("λ above max_level is not clamped (huge or infinite derivatives): the clamp is missing above "
                 "max_level", *b(upper=False)),
        _mistake(LEVEL_NAN_DROPPED, *dropped),
        _mistake("λ is log2(ρ²), twice log2 ρ: with ρ² = u² + v², λ = ½·log2(ρ²)", *b(k=2.0)),
        _mistake("λ is off by +1 level everywhere", *b(shift=1.0)),
        _mistake("λ is off by -1 level everywhere", *b(shift=-1.0)),
        _mistake("the bias is not added: λ = log2 ρ + bias, then the clamp",
                 *_level_bounds(dx, dy, size, 0.0, max_level, slack=slack)),
        _mistake("the bias is added after the clamp: λ = clamp(log2 ρ + bias, 0, max_level)",
                 *(a + np.broadcast_to(np.asarray(bias, np.float64), (n,))
                   for a in _level_bounds(dx, dy, size, 0.0, max_level, slack=slack))),
    )


def level_classes(dx, dy, size, bias, max_level) -> np.ndarray:
    """(N,) the input class of each mip_level row, for partial credit by class."""
    dxs, dys = _texel_derivatives(dx, dy, size)
    a = np.hstack([dxs, dys])
    lam = mip_lambda(dx, dy, size, bias, max_level)
    bias = np.broadcast_to(np.asarray(bias, np.float64), lam.shape)
    return np.select([np.isnan(a).any(axis=1), np.isinf(a).any(axis=1), (a == 0).all(axis=1), bias != 0, lam <= 0],
                     ["NaN derivatives", "infinite derivatives", "zero derivatives", "with a bias", "magnification"],
                     "minification")


# --- sampling the pyramid --------------------------------------------------------------------------------


def _wrap(i: np.ndarray, n: int, wrap: int) -> np.ndarray:
    return np.clip(i, 0, n - 1) if wrap == 1 else np.mod(i, n)


def bilinear_level(level: np.ndarray, st: np.ndarray, wrap: int) -> np.ndarray:
    """GL's LINEAR at one level (texel centres at half integers), REPEAT (wrap 0) or CLAMP_TO_EDGE (1)."""
    h, w = level.shape[:2]
    u = st[:, 0] * w - 0.5
    v = st[:, 1] * h - 0.5
    i0, j0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
    a, b = (u - i0)[:, None], (v - j0)[:, None]
    i1, j1 = _wrap(i0 + 1, w, wrap), _wrap(j0 + 1, h, wrap)
    i0, j0 = _wrap(i0, w, wrap), _wrap(j0, h, wrap)
    lv = np.asarray(level, np.float64)
    return ((1 - a) * (1 - b) * lv[j0, i0] + a * (1 - b) * lv[j0, i1] + (1 - a) * b * lv[j1, i0]
            + a * b * lv[j1, i1])


def mip_nearest_level(lam: np.ndarray, q: int) -> np.ndarray:
    """GL's preferred nearest-mip level: d = ⌈λ + ½⌉ − 1 for λ > ½, else 0; clamped to q."""
    lam = np.asarray(lam, np.float64)
    return np.clip(np.where(lam > 0.5, np.ceil(lam + 0.5) - 1, 0), 0, q).astype(int)


def sample_mip_nearest(levels: list[np.ndarray], st: np.ndarray, lam: np.ndarray, wrap: int) -> np.ndarray:
    d = mip_nearest_level(lam, len(levels) - 1)
    out = np.zeros((len(st), levels[0].shape[2]))
    for k in np.unique(d):
        sel = d == k
        out[sel] = bilinear_level(levels[k], st[sel], wrap)
    return out


def sample_trilinear(levels: list[np.ndarray], st: np.ndarray, lam: np.ndarray, wrap: int) -> np.ndarray:
    q = len(levels) - 1
    lam = np.clip(np.asarray(lam, np.float64), 0, q)
    d1 = np.floor(lam).astype(int)
    d2 = np.minimum(d1 + 1, q)
    f = (lam - d1)[:, None]
    samples = [bilinear_level(lv, st, wrap) for lv in levels]
    s = np.stack(samples)
    n = np.arange(len(st))
    return (1 - f) * s[d1, n] + f * s[d2, n]


def _per_wrap(fn, st, wrap, *args) -> np.ndarray:
    """fn(st[sel], *args[sel], m) for each wrap mode m of the (N,) wrap, gathered: (N, c)."""
    st = np.asarray(st, np.float64)
    wrap = np.broadcast_to(np.asarray(wrap).astype(int), (len(st),))
    out = None
    for m in np.unique(wrap):
        sel = wrap == m
        v = fn(st[sel], *(np.asarray(a)[sel] for a in args), int(m))
        out = np.zeros((len(st), v.shape[1])) if out is None else out
        out[sel] = v
    return out


def _sampler_bounds(levels, st, lam, wrap, name: str, tol: float):
    """(value, low, high) (N, c) of a mip sampler; for nearest-mip at λ within rounding of k + ½ either level."""
    fn = sample_mip_nearest if name == "sample_mip_nearest" else sample_trilinear
    lam = np.asarray(lam, np.float64)
    at = lambda shift: _per_wrap(lambda s, l, m: fn(levels, s, l + shift, m), st, wrap, lam)  # noqa: E731
    value = at(0.0)
    alts = [at(-1e-5), at(1e-5)] if name == "sample_mip_nearest" else [value]
    return value, np.minimum.reduce(alts) - tol, np.maximum.reduce(alts) + tol


BLEND_HINT = "blend levels ⌊λ⌋ and ⌊λ⌋ + 1 by frac(λ)"


def sampler_expectation(levels, st, lam, wrap, name: str, tol: float) -> Expectation:
    """sample_mip_nearest or sample_trilinear on the oracle's pyramid, with the usual mistakes' outputs: a level
    off by one, (trilinear) one level only, the other wrap mode."""
    q = len(levels) - 1
    lam = np.asarray(lam, np.float64)
    wrap = np.broadcast_to(np.asarray(wrap).astype(int), (len(lam),))
    value, low, high = _sampler_bounds(levels, st, lam, wrap, name, tol)
    mistakes = [_mistake(f"The results are those of level λ {k:+d}: the level is off by one",
                         *_sampler_bounds(levels, st, np.clip(lam + k, 0, q), wrap, name, tol)) for k in (1, -1)]
    if name == "sample_trilinear":
        mistakes += [
            _mistake("The results are those of the nearest level alone: " + BLEND_HINT,
                     *_sampler_bounds(levels, st, np.clip(lam, 0, q), wrap, "sample_mip_nearest", tol)),
            _mistake("The results are those of level ⌊λ⌋ alone: " + BLEND_HINT,
                     *_sampler_bounds(levels, st, np.floor(np.clip(lam, 0, q)), wrap, name, tol))]
    mistakes.append(_mistake("The wrap modes are exchanged: wrap 0 is REPEAT, 1 is CLAMP_TO_EDGE",
                             *_sampler_bounds(levels, st, lam, 1 - wrap, name, tol)))
    return Expectation(value=value, low=low, high=high, components=("r", "g", "b", "a"), mistakes=tuple(mistakes))


def sampler_classes(lam, q: int) -> np.ndarray:
    lam = np.asarray(lam, np.float64)
    return np.select([lam <= 0, lam >= q], ["λ ≤ 0 (level 0)", "λ at or beyond the last level"], "λ between levels")


# --- RIP map ---------------------------------------------------------------------------------------------


def rip_levels(dx, dy, size, max_levels) -> np.ndarray:
    """Per-axis levels: λ_u = log2(max(|u_x|, |u_y|)), λ_v = log2(max(|v_x|, |v_y|)), each clamped; NaN → the last."""
    dxs, dys = _texel_derivatives(dx, dy, size)
    with np.errstate(all="ignore"):
        m = np.stack([np.maximum(np.abs(dxs[:, 0]), np.abs(dys[:, 0])),
                      np.maximum(np.abs(dxs[:, 1]), np.abs(dys[:, 1]))], axis=1)
        lam = np.log2(m)
    lam = np.where(np.isnan(lam), np.asarray(max_levels, np.float64), lam)
    return np.clip(lam, 0, np.asarray(max_levels, np.float64))


def rip_levels_nan_dropped(dx, dy, size, max_levels) -> np.ndarray:
    """The levels of a sample_rip that tests isnan after max(): GLSL's max() drops a NaN operand (llvmpipe's does),
    so a NaN in one of u_x, u_y leaves the other's level (NaN, then the last level, only when both are)."""
    with np.errstate(all="ignore"):
        m = np.fmax(np.abs(np.asarray(dx, np.float64)), np.abs(np.asarray(dy, np.float64))) * size
        lam = np.log2(m)
    return np.clip(np.where(np.isnan(lam), max_levels, lam), 0, max_levels)


def sample_rip(rip, st, dx, dy, wrap: int, levels=rip_levels) -> np.ndarray:
    """Bilinear in each of the four RIP levels around (λ_u, λ_v), blended by their fractions (every level sampled
    at every st, then gathered); `levels` computes (λ_u, λ_v) (rip_levels, or a known mistake)."""
    qu, qv = len(rip[0]) - 1, len(rip) - 1
    h, w = rip[0][0].shape[:2]
    lam = levels(dx, dy, np.array([w, h], np.float64), np.array([qu, qv], np.float64))
    iu, iv = np.floor(lam[:, 0]).astype(int), np.floor(lam[:, 1]).astype(int)
    fu, fv = (lam[:, 0] - iu)[:, None], (lam[:, 1] - iv)[:, None]
    st = np.asarray(st, np.float64)
    s = np.stack([np.stack([bilinear_level(lv, st, wrap) for lv in row]) for row in rip])  # (qv+1, qu+1, N, c)
    n = np.arange(len(st))

    def at(i, j):
        return s[np.minimum(j, qv), np.minimum(i, qu), n]

    return ((1 - fv) * ((1 - fu) * at(iu, iv) + fu * at(iu + 1, iv))
            + fv * ((1 - fu) * at(iu, iv + 1) + fu * at(iu + 1, iv + 1)))


def rip_expectation(rip, st, dx, dy, wrap, tol: float) -> Expectation:
    """sample_rip on `rip`, with the usual mistakes' outputs: a NaN dropped by max(), λ_u and λ_v swapped."""
    dx, dy = np.asarray(dx, np.float64), np.asarray(dy, np.float64)
    run = lambda **kw: _per_wrap(lambda s, a, b, m: sample_rip(rip, s, a, b, m, **kw), st, wrap, dx, dy)  # noqa: E731
    value = run()
    swapped = _per_wrap(lambda s, a, b, m: sample_rip(rip, s, a[:, ::-1], b[:, ::-1], m), st, wrap, dx, dy)
    bounds = lambda v: (v, v - tol, v + tol)  # noqa: E731
    return Expectation(value=value, low=value - tol, high=value + tol, components=("r", "g", "b", "a"), mistakes=(
        _mistake("a NaN derivative was dropped: GLSL's max() may drop a NaN operand (llvmpipe's does), so test isnan "
                 "on dst_dx and dst_dy before max(); NaN in u_x or u_y gives λ_u the last level (the same for v)",
                 *bounds(run(levels=rip_levels_nan_dropped))),
        _mistake("λ_u and λ_v are swapped: λ_u = log2 max(|u_x|, |u_y|) with u = s·w, λ_v = log2 max(|v_x|, |v_y|) "
                 "with v = t·h", *bounds(swapped))))


def derivative_classes(dx, dy) -> np.ndarray:
    a = np.hstack([np.asarray(dx, np.float64), np.asarray(dy, np.float64)])
    return np.select([np.isnan(a).any(axis=1), np.isinf(a).any(axis=1), (a == 0).any(axis=1)],
                     ["NaN derivatives", "infinite derivatives", "zero derivatives"], "finite derivatives")


# --- summed-area table lookups -----------------------------------------------------------------------------


def sat_rectangle(st, dx, dy, size) -> tuple[np.ndarray, np.ndarray]:
    """The footprint's axis-aligned rectangle in texels, snapped to texel edges, at least one texel per axis:
    centre c = st·size, half-sizes h = (|u_x| + |u_y|, |v_x| + |v_y|)/2 (NaN → 0, at most size/2);
    lo = ⌊c − h + ½⌋, hi = ⌊c + h + ½⌋ kept in [lo + 1, lo + size]. Returns unwrapped integer corners (N, 2)."""
    size = np.asarray(size, np.float64)
    dxs, dys = _texel_derivatives(dx, dy, size)
    c = np.asarray(st, np.float64) * size
    half = 0.5 * (np.abs(dxs) + np.abs(dys))
    half = np.minimum(np.nan_to_num(half, nan=0.0, posinf=1e9), size / 2)  # at most the whole texture
    lo = np.floor(c - half + 0.5)
    hi = np.minimum(np.maximum(np.floor(c + half + 0.5), lo + 1), lo + size)
    return lo.astype(np.int64), hi.astype(np.int64)


def sample_sat(image: np.ndarray, st, dx, dy, wrap: int) -> np.ndarray:
    """The exact average over sat_rectangle: REPEAT wraps the rectangle around (texels mod size); CLAMP keeps
    its part inside the texture (at least the edge texel)."""
    h, w = image.shape[:2]
    lo, hi = sat_rectangle(st, dx, dy, (w, h))
    img = np.asarray(image, np.float64)
    if not np.isfinite(img).all():  # 0 · inf is NaN: the weighted sums below would spread it
        return np.stack([_box_mean(img, a, b, wrap) for a, b in zip(lo, hi)]) if len(lo) else np.zeros((0, img.shape[2]))
    if wrap == 1:  # CLAMP: the part inside the texture, at least the edge texel
        lo = np.clip(lo, 0, [w - 1, h - 1])
        hi = np.clip(hi, lo + 1, [w, h])
    # texel i is in [lo, hi) mod size iff (i − lo) mod size < hi − lo (hi − lo ≤ size: none counted twice; for
    # CLAMP, lo ≥ 0 and hi ≤ size, so the mod changes nothing)
    cols = np.mod(np.arange(w)[None, :] - lo[:, :1], w) < (hi[:, :1] - lo[:, :1])
    rows = np.mod(np.arange(h)[None, :] - lo[:, 1:], h) < (hi[:, 1:] - lo[:, 1:])
    area = (cols.sum(axis=1) * rows.sum(axis=1)).astype(np.float64)[:, None]
    # Σ rows[y] img[y, x] cols[x]: the 0/1 weights' products are exact and the zeros add nothing, so each sum runs
    # over the box's texels alone, in float64: as exact as their mean, without a Python loop over the boxes
    out = np.empty((len(lo), img.shape[2]))
    for k in range(0, len(lo), 2048):  # (2048, w, c) float64 at a time
        part = (rows[k:k + 2048].astype(np.float64) @ img.reshape(h, -1)).reshape(-1, w, img.shape[2])
        out[k:k + 2048] = np.einsum("nxc,nx->nc", part, cols[k:k + 2048].astype(np.float64))
    return out / area


def _box_mean(img: np.ndarray, lo, hi, wrap: int) -> np.ndarray:
    """sample_sat's average over one rectangle, texel by texel (a texture holding ±inf or NaN)."""
    h, w = img.shape[:2]
    if wrap == 1:
        x0, y0 = np.clip(lo, 0, [w - 1, h - 1])
        return box_average(img, (x0, y0), tuple(np.clip(hi, [x0 + 1, y0 + 1], [w, h])))
    xs, ys = np.mod(np.arange(lo[0], hi[0]), w), np.mod(np.arange(lo[1], hi[1]), h)
    return img[np.ix_(ys, xs)].mean(axis=(0, 1))


def _box_sums(image: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The exact sums over texels [lo, hi) (N, c), NaN where the box is not inside the image or empty."""
    img = np.asarray(image, np.float64)
    h, w = img.shape[:2]
    prefix = np.zeros((h + 1, w + 1, img.shape[2]))
    prefix[1:, 1:] = img.cumsum(axis=0).cumsum(axis=1)
    valid = (lo >= 0).all(axis=1) & (hi[:, 0] <= w) & (hi[:, 1] <= h) & (hi > lo).all(axis=1)
    x0, y0 = np.clip(lo[:, 0], 0, w), np.clip(lo[:, 1], 0, h)
    x1, y1 = np.clip(hi[:, 0], 0, w), np.clip(hi[:, 1], 0, h)
    s = prefix[y1, x1] - prefix[y0, x1] - prefix[y1, x0] + prefix[y0, x0]
    return np.where(valid[:, None], s, np.nan)


def _no_carry_sums(table: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(C_dh + C_gb) − (C_db + C_gh) on the tables' 32-bit words with every carry and borrow dropped, read as a
    signed 64-bit integer (N, c) float64."""
    t = np.asarray(table).astype(np.uint64, copy=False)
    x0, y0, x1, y1 = lo[:, 0], lo[:, 1], hi[:, 0], hi[:, 1]
    mask = np.uint64(0xFFFFFFFF)
    lo_w = lambda a: a & mask  # noqa: E731
    hi_w = lambda a: a >> np.uint64(32)  # noqa: E731
    dh, gb, db, gh = t[y1, x1], t[y0, x0], t[y0, x1], t[y1, x0]
    with np.errstate(over="ignore"):
        low = ((lo_w(dh) + lo_w(gb)) - (lo_w(db) + lo_w(gh))) & mask
        high = ((hi_w(dh) + hi_w(gb)) - (hi_w(db) + hi_w(gh))) & mask
        return ((high << np.uint64(32)) | low).view(np.int64).astype(np.float64)


CORNERS = {"C_dh = table[y1, x1]": (1, 1), "C_db = table[y0, x1]": (1, 0), "C_gh = table[y1, x0]": (0, 1),
           "C_gb = table[y0, x0]": (0, 0)}
_SIGN = {(1, 1): 1, (0, 0): 1, (1, 0): -1, (0, 1): -1}


def sat_box_expectation(image, lo, hi, tol: float, table: np.ndarray, scale: np.ndarray) -> Expectation:
    """sat_box on `table` (build_sat's contract for `image`, with `scale`) against the exact averages of texels
    [lo, hi), with the usual mistakes' outputs: the sum not divided by the area, a corner off by one texel, a
    corner term missing, the carries dropped."""
    lo, hi = np.asarray(lo, np.int64), np.asarray(hi, np.int64)
    value = np.stack([box_average(image, tuple(a), tuple(b)) for a, b in zip(lo, hi)])
    area = ((hi[:, 0] - lo[:, 0]) * (hi[:, 1] - lo[:, 1])).astype(np.float64)[:, None]
    bounds = lambda v: (v, v - tol * np.maximum(1, np.abs(v)), v + tol * np.maximum(1, np.abs(v)))  # noqa: E731
    mistakes = [_mistake("That is the box's sum, not its average: divide by the area (x1 − x0)(y1 − y0)",
                         *bounds(value * area))]
    for d in ((-1, 0, 0, 0), (0, -1, 0, 0), (0, 0, -1, 0), (0, 0, 0, -1), (1, 0, 0, 0), (0, 1, 0, 0),
              (0, 0, 1, 0), (0, 0, 0, 1), (-1, -1, 0, 0), (0, 0, -1, -1), (1, 1, 0, 0), (0, 0, 1, 1),
              (-1, -1, -1, -1), (1, 1, 1, 1)):
        l2, h2 = lo + np.array(d[:2]), hi + np.array(d[2:])
        sums = _box_sums(image, l2, h2)
        which = "lower-left (lo)" if any(d[:2]) else "upper-right (hi)"
        shift = _t(d[:2] if any(d[:2]) else d[2:], 0)
        with np.errstate(all="ignore"):
            cands = (sums / area, sums / ((h2[:, 0] - l2[:, 0]) * (h2[:, 1] - l2[:, 1]))[:, None])
        # a box outside the table has NaN bounds: no output matches it there
        mistakes.append(_mistake(
            f"That is the average over a box whose {which} corner is shifted by {shift} texel: a corner is off by "
            "one texel. table[y, x] sums the texels x' < x, y' < y: the box [x0, x1) × [y0, y1) uses table rows y0, "
            "y1 and columns x0, x1", np.nan_to_num(cands[0], nan=np.inf), np.fmin(*cands) - tol, np.fmax(*cands) + tol))
    t = np.asarray(table).view(np.int64).astype(np.float64) / np.asarray(scale, np.float64)  # each corner's sum
    for name, (cx, cy) in CORNERS.items():
        corner = t[np.where(cy, hi[:, 1], lo[:, 1]), np.where(cx, hi[:, 0], lo[:, 0])]
        mistakes.append(_mistake(f"A corner term is missing ({name}): C = (C_dh − C_db − C_gh + C_gb) / area",
                                 *bounds(value - _SIGN[(cx, cy)] * corner / area)))
    dropped = _no_carry_sums(table, lo, hi) / np.asarray(scale, np.float64) / area
    mistakes.append(_mistake("The low words' carries and borrows do not reach the high words: add the low words with "
                             "uaddCarry and subtract them with usubBorrow, then add the carry (subtract the borrow) "
                             "in the high words", *bounds(dropped)))
    return Expectation(value=value, low=value - tol, high=value + tol, components=("r", "g", "b", "a"),
                       mistakes=tuple(mistakes))


def sat_box_classes(lo) -> np.ndarray:
    lo = np.asarray(lo)
    return np.where((lo == 0).any(axis=1), "boxes on the table's first row or column", "other boxes")


def sample_sat_expectation(image, st, dx, dy, wrap, tol: float) -> Expectation:
    """sample_sat against the exact average over the snapped box, with the usual mistakes' outputs: the other wrap
    mode (REPEAT without the split, CLAMP wrapped), half-sizes not halved or taken as a max, corners not snapped
    by + ½."""
    st, dx, dy = (np.asarray(a, np.float64) for a in (st, dx, dy))
    wrap = np.broadcast_to(np.asarray(wrap).astype(int), (len(st),))
    size = np.array([image.shape[1], image.shape[0]], np.float64)
    run = lambda s, a, b, w: _per_wrap(lambda s_, a_, b_, m: sample_sat(image, s_, a_, b_, m), s, w, a, b)  # noqa: E731
    value = run(st, dx, dy, wrap)
    bounds = lambda v: (v, v - tol, v + tol)  # noqa: E731
    with np.errstate(invalid="ignore"):
        m = np.column_stack([np.fmax(np.abs(dx[:, 0]), np.abs(dy[:, 0])), np.fmax(np.abs(dx[:, 1]), np.abs(dy[:, 1]))])
    no_split = ("WRAP_REPEAT: move lo into [0, size) and split the box where it crosses the right or top edge (up to "
                "four boxes, each weighted by its area)")
    clamped = lambda s: np.where((wrap == 0)[:, None], run(s, dx, dy, 1 + 0 * wrap), value)  # noqa: E731
    return Expectation(value=value, low=value - tol, high=value + tol, components=("r", "g", "b", "a"), mistakes=(
        # REPEAT clamped, of st as given or wrapped first (the solution wraps st into [0, 1) before the box)
        _mistake(no_split, *bounds(clamped(st))), _mistake(no_split, *bounds(clamped(np.mod(st, 1.0)))),
        _mistake("WRAP_CLAMP: keep the box's part inside the texture (at least the edge texel), do not wrap it",
                 *bounds(np.where((wrap == 1)[:, None], run(st, dx, dy, 0 * wrap), value))),
        _mistake("the half-sizes are not halved: h = (|u_x| + |u_y|, |v_x| + |v_y|) / 2",
                 *bounds(run(st, 2 * dx, 2 * dy, wrap))),
        _mistake("the half-sizes are the max of the two derivatives: h = (|u_x| + |u_y|, |v_x| + |v_y|) / 2, the sum",
                 *bounds(run(st, m, 0 * m, wrap))),
        _mistake("the corners are not snapped to the nearest texel edge: lo = ⌊c − h + ½⌋, hi = ⌊c + h + ½⌋",
                 *bounds(run(st - 0.5 / size, dx, dy, wrap)))))


def sample_sat_classes(st, dx, dy, size, wrap) -> np.ndarray:
    lo, hi = sat_rectangle(st, dx, dy, size)
    crosses = ((lo < 0) | (hi > np.asarray(size))).any(axis=1)
    wrap = np.broadcast_to(np.asarray(wrap).astype(int), (len(lo),))
    where = np.where(crosses, np.where(wrap == 0, "repeat across the edge", "clamp at the edge"), "inside the texture")
    special = derivative_classes(dx, dy)
    return np.where(special == "finite derivatives", where, special)


# --- the seam: seamless_gradients (Tarini 2012) --------------------------------------------------------------
# A probe runs one fragment per input on a target `width` inputs wide (framework.probe.MAX_WIDTH once there are
# more inputs than that), so dFdx and dFdy inside the hook difference the four inputs of one 2×2 quad: columns
# 2i and 2i+1 of rows 2j and 2j+1. The inputs come as quads: a continuous u(x, y) = u0 + a·x + b·y (x, y ∈ {0, 1}),
# |a_u| + |b_u| < ½, handed to the hook as a mapping gives it, wrapped into one turn [j + m, j + m + 1) (j = 0 as
# fract(u), j = ½ as an atan2 in [−π, π); m a whole number of turns): where u crosses j the input jumps by 1, the
# seam. At most one of the two u's of Tarini (fract u, jumping at the integers; fract(u + ½) − ½, at the half
# integers) jumps inside a quad, and a quad linear in x and y has the same coarse and fine derivatives.

SEAM_KINDS = ("the seam (u jumps by 1) along x", "the seam along y", "the seam at the quad's far corner",
              "u crosses the half turn along x", "u crosses the half turn along y", "no seam, no half turn")


def seam_quads(n: int, seed: int = 0, turns: int = 1, steps: tuple[float, float] = (2e-3, 0.2)) -> dict:
    """n quads, kind (n,) an index of SEAM_KINDS in turn: the seam crossed between the quad's columns, its rows,
    only at its far corner; the half turn away from the seam crossed between columns or rows; neither.
    uv0 (n, 2), a = uv(1, 0) − uv(0, 0), b = uv(0, 1) − uv(0, 0) (continuous u), jump (n,) 0 or ½ (where the
    input wraps), turns (n,) m within [−turns, turns]; |a_u|, |b_u| within `steps` (at most 0.22 each, so that
    a quad spans less than ½ in u); v continuous, its steps up to ¼."""
    rng = np.random.default_rng(seed)
    kind = np.arange(n) % len(SEAM_KINDS)
    jump = rng.choice([0.0, 0.5], n)
    lo, hi = math.log2(steps[0]), math.log2(min(steps[1], 0.22))
    step = 2.0 ** rng.uniform(lo, hi, (n, 2))
    sign = rng.choice([-1.0, 1.0], (n, 2))
    k = jump + np.where(kind >= 3, 0.5, 0.0)  # where u crosses: the seam, or half a turn from it
    frac = rng.uniform(0.15, 0.85, n)  # how far between the two pixels
    a_u, b_u = sign[:, 0] * step[:, 0], sign[:, 1] * step[:, 1]
    along_x = (kind == 0) | (kind == 3)
    along_y = (kind == 1) | (kind == 4)
    # along one axis: the other's step small enough not to cross as well (less than the margin to the crossing)
    b_u = np.where(along_x, b_u * 0.1 * np.minimum(frac, 1 - frac), b_u)
    a_u = np.where(along_y, a_u * 0.1 * np.minimum(frac, 1 - frac), a_u)
    u0 = np.where(along_x, k - frac * a_u, np.where(along_y, k - frac * b_u, 0.0))
    corner = kind == 2  # same signs; u0, u0 + a, u0 + b on one side, u0 + a + b on the other
    b_u = np.where(corner, np.abs(b_u) * np.sign(a_u), b_u)
    reach = np.maximum(np.abs(a_u), np.abs(b_u)) + frac * np.minimum(np.abs(a_u), np.abs(b_u))
    u0 = np.where(corner, k - np.sign(a_u) * reach, u0)
    free = kind == 5  # the quad's u range inside a quarter turn between a seam and a half turn
    span = np.abs(a_u) + np.abs(b_u)
    lowest = rng.choice([0.0, 0.5], n) + 0.02 + rng.uniform(0, 1, n) * np.maximum(0.0, 0.46 - span)
    u0 = np.where(free, lowest - np.minimum(a_u, 0) - np.minimum(b_u, 0), u0)
    v0 = rng.uniform(-3.0, 3.0, n)
    dv = rng.normal(size=(n, 2)) * 2.0 ** rng.uniform(-8, -2, (n, 2))
    return {"uv0": np.column_stack([u0, v0]), "a": np.column_stack([a_u, dv[:, 0]]),
            "b": np.column_stack([b_u, dv[:, 1]]), "kind": kind, "jump": jump,
            "turns": rng.integers(-turns, turns + 1, n).astype(np.float64)}


def quad_inputs(quads: dict, width: int) -> tuple[np.ndarray, np.ndarray]:
    """The quads' pixels as a probe's inputs (float32, N = 2·width: two rows of `width`), u wrapped into the
    quad's turn [jump + m, jump + m + 1), and each input's quad. Quad q: columns 2q, 2q + 1 of rows 0 and 1
    (quads repeated to fill the rows; width even)."""
    x = np.arange(width)
    q = np.tile((x // 2) % len(quads["uv0"]), 2)
    px = np.tile(x % 2, 2)[:, None]
    py = np.repeat([0, 1], width)[:, None]
    uv = quads["uv0"][q] + quads["a"][q] * px + quads["b"][q] * py
    j = quads["jump"][q]
    uv[:, 0] = np.mod(uv[:, 0] - j, 1.0) + j + quads["turns"][q]
    return uv.astype(np.float32), q


def quad_corners(uv: np.ndarray, width: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each input's quad's pixels (0, 0), (1, 0), (0, 1), float64 (N, 2) each, as laid out by quad_inputs."""
    u = np.asarray(uv, np.float64).reshape(2, width, 2)
    c00 = np.repeat(u[0, 0::2], 2, axis=0)
    c10 = np.repeat(u[0, 1::2], 2, axis=0)
    c01 = np.repeat(u[1, 0::2], 2, axis=0)
    return (np.tile(c, (2, 1)) for c in (c00, c10, c01))


SEAM_PICK = ("the derivatives of the u whose fwidth = |dFdx| + |dFdy| is smaller (fwidth sees a jump along y as well "
             "as along x)")


def _tarini_candidates(c00, c10, c01):
    """(d1, d2): the steps (∂/∂x, ∂/∂y) of u1 = fract(u) and u2 = fract(u + ½) − ½ across the quad, (N, 2) each."""
    u1 = [c[:, 0] - np.floor(c[:, 0]) for c in (c00, c10, c01)]
    u2 = [c[:, 0] + 0.5 - np.floor(c[:, 0] + 0.5) - 0.5 for c in (c00, c10, c01)]
    return tuple(np.column_stack([u[1] - u[0], u[2] - u[0]]) for u in (u1, u2))


def seamless_gradients(uv: np.ndarray, width: int) -> Expectation:
    """What seamless_gradients must return for each input of quad_inputs' layout, (∂u/∂x, ∂v/∂x, ∂u/∂y, ∂v/∂y):
    u's steps across the quad taken the short way round the texture, d − round(d) ∈ [−½, ½] (u and u ± 1 are
    the same point), v's as they are. Within the float32 rounding of the inputs (fract and the ½ shift each
    round once): 8 ulps of the quad's largest |u|, |v| or 1. With the usual mistakes' outputs: the input's own
    jump kept, the u with the larger fwidth taken, the u picked by dFdx alone, duv_dx and duv_dy swapped."""
    c00, c10, c01 = quad_corners(uv, width)
    dx, dy = c10 - c00, c01 - c00
    raw = np.column_stack([dx, dy])
    dx[:, 0] -= np.round(dx[:, 0])
    dy[:, 0] -= np.round(dy[:, 0])
    value = np.column_stack([dx, dy])
    scale = np.maximum(np.abs(np.stack([c00, c10, c01])).max(axis=(0, 2)), 1.0)
    tol = (16 * EPS32 * scale)[:, None]
    d1, d2 = _tarini_candidates(c00, c10, c01)
    fw1, fw2 = np.abs(d1).sum(axis=1), np.abs(d2).sum(axis=1)
    with_u = lambda du: np.column_stack([du[:, 0], value[:, 1], du[:, 1], value[:, 3]])  # noqa: E731
    larger = with_u(np.where((fw1 > fw2)[:, None], d1, d2))
    by_dfdx = with_u(np.where((np.abs(d1[:, 0]) <= np.abs(d2[:, 0]))[:, None], d1, d2))
    bounds = lambda v: (v, v - tol, v + tol)  # noqa: E731
    return Expectation(value=value, low=value - tol, high=value + tol,
                       components=("∂u/∂x", "∂v/∂x", "∂u/∂y", "∂v/∂y"), mistakes=(
        _mistake("duv_dx and duv_dy are swapped: duv_dx = (∂u/∂x, ∂v/∂x), duv_dy = (∂u/∂y, ∂v/∂y)",
                 *bounds(value[:, [2, 3, 0, 1]])),
        _mistake("the input's own jump is still in the derivatives: where u wraps, dFdx(u) ≈ ±1 (the footprint seems "
                 "to cover the whole texture); take u1 = fract(u) and u2 = fract(u + ½) − ½ and the derivatives of "
                 "the one whose fwidth is smaller", *bounds(raw)),
        _mistake("the u with the larger fwidth was taken: near a jump, the one that wraps (dFdx ≈ ±1); take the "
                 "derivatives of the one whose fwidth is smaller", *bounds(larger)),
        _mistake(SEAM_PICK, *bounds(by_dfdx))))


# --- inputs for probes (the project's tests and the autograder share them) -------------------------------


def sat_footprints(w: int, h: int, n: int = 1200, seed: int = 9):
    """(st, dx, dy) for sample_sat: random footprints, magnified to wider than the texture, away from the
    snapping points (c ± half exactly on a half texel, where float32 may pick either texel)."""
    rng = np.random.default_rng(seed)
    st = rng.uniform(-1, 2, (n, 2))
    dx = rng.normal(size=(n, 2)) * 2.0 ** rng.uniform(-8, 1, (n, 1))
    dy = rng.normal(size=(n, 2)) * 2.0 ** rng.uniform(-8, 1, (n, 1))
    st, dx, dy = (a.astype(np.float32) for a in (st, dx, dy))
    keep = sat_snap_distance(st, dx, dy, (w, h)) > 1e-3
    return st[keep], dx[keep], dy[keep]


def sat_snap_distance(st, dx, dy, size) -> np.ndarray:
    """How far (in texels) each footprint's corners c ∓ h + ½ lie from the integers where sat_rectangle's floor
    switches, the nearest over both corners and axes (N,): where float32 rounding may legally pick either texel."""
    size = np.asarray(size, np.float64)
    c = np.asarray(st, np.float64) * size
    dxs, dys = _texel_derivatives(dx, dy, size)
    with np.errstate(invalid="ignore"):
        half = np.minimum(np.nan_to_num(0.5 * (np.abs(dxs) + np.abs(dys)), nan=0.0, posinf=1e9), size / 2)
    return np.minimum(np.abs((c - half) % 1 - 0.5), np.abs((c + half) % 1 - 0.5)).min(axis=1)


def level_probes(seed: int = 0):
    """(dx, dy, size, bias, max_level) as float32-representable float64: random footprints from magnification
    to far minification, with and without bias, plus zero, tiny, huge, infinite and NaN derivatives."""
    rng = np.random.default_rng(seed)
    n = 2000
    size = rng.choice([1, 7, 64, 256, 1024, 4096], size=(n, 2)).astype(np.float64)
    scale = 10.0 ** rng.uniform(-5, 1, size=(n, 1))
    dx = rng.normal(size=(n, 2)) * scale
    dy = rng.normal(size=(n, 2)) * scale
    bias = np.where(rng.random(n) < 0.3, rng.uniform(-2, 2, n), 0.0)
    max_level = np.floor(np.log2(size.max(axis=1)))
    special = [
        ((0, 0), (0, 0)), ((1e-30, 0), (0, 1e-30)), ((1e-45, 0), (0, 0)), ((1e20, 0), (0, 1e20)),
        ((3e38, 3e38), (0, 0)), ((np.inf, 0), (0, 0)), ((0, -np.inf), (0, 0)), ((np.nan, 0), (0, 0)),
        ((0, 0), (np.nan, np.nan)), ((np.inf, np.nan), (0, 0)), ((1 / 256, 0), (0, 1 / 256)),
        ((1 / 512, 0), (0, 1 / 512)), ((0.5, 0.5), (0.5, -0.5)), ((-1e-3, 2e-3), (4e-3, -1e-4)),
    ]
    k = len(special)
    dx = np.vstack([dx, [s[0] for s in special]]).astype(np.float32).astype(np.float64)
    dy = np.vstack([dy, [s[1] for s in special]]).astype(np.float32).astype(np.float64)
    return (dx, dy, np.vstack([size, np.full((k, 2), 256.0)]), np.concatenate([bias, np.zeros(k)]),
            np.concatenate([max_level, np.full(k, 8.0)]))
