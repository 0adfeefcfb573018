"""Float64 oracles for 03_prefiltering, written from the slides and the GL spec (§8.14), independently of the
solutions: the pyramid by prefix integrals, level selection with dEQP's legal bounds, the samplers, and the
summed-area table; plus the diagnoses that turn a failed probe into a message that names the likely mistake.

Images are (H, W, C) in GL's layout (row 0 = t = 0).
"""

from __future__ import annotations

import math

import numpy as np

from framework.oracles.expect import EPS32, Expectation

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


def mip_lambda_expectation(dx, dy, size, bias, max_level, slack: float = 2e-3) -> Expectation:
    """dEQP's legal interval: log2(max(m_u, m_v)) … log2(m_u + m_v) (+ bias, ± float slack), then clamped."""
    dx, dy = _texel_derivatives(dx, dy, size)
    bias = np.broadcast_to(np.asarray(bias, np.float64), (len(dx),))
    max_level = np.broadcast_to(np.asarray(max_level, np.float64), (len(dx),))
    with np.errstate(all="ignore"):
        mu = np.maximum(np.abs(dx[:, 0]), np.abs(dy[:, 0]))
        mv = np.maximum(np.abs(dx[:, 1]), np.abs(dy[:, 1]))
        low = np.log2(np.maximum(mu, mv)) + bias - slack
        high = np.log2(mu + mv) + bias + slack
    value = mip_lambda(dx / size, dy / size, size, bias, max_level)
    nan = np.isnan(low) | np.isnan(high)
    low = np.where(nan, max_level, np.clip(low, 0.0, max_level))
    high = np.where(nan, max_level, np.clip(high, 0.0, max_level))
    return Expectation(value=value[:, None], low=low[:, None], high=high[:, None])


def diagnose_mip_level(dx, dy, size, bias, max_level, got: np.ndarray, ok: np.ndarray) -> str:
    """One message naming the most likely mistake behind the rejected rows."""
    got = np.asarray(got, np.float64).reshape(-1)
    bad = ~ok
    if not bad.any():
        return ""
    g = got[bad]
    ml = np.broadcast_to(np.asarray(max_level, np.float64), got.shape)[bad]
    b = np.broadcast_to(np.asarray(bias, np.float64), got.shape)[bad]
    i = int(np.flatnonzero(bad)[0])
    dxi, dyi = np.asarray(dx)[i], np.asarray(dy)[i]
    exp = mip_lambda(dx, dy, size, bias, max_level)
    sz = np.broadcast_to(np.asarray(size, np.float64), np.asarray(dx).shape)[i]
    where = (f"mip_level(dst_dx=({dxi[0]:.6g}, {dxi[1]:.6g}), dst_dy=({dyi[0]:.6g}, {dyi[1]:.6g}), "
             f"size=({sz[0]:g}, {sz[1]:g}), "
             f"bias={float(np.broadcast_to(bias, got.shape)[i])}, max_level={float(np.broadcast_to(max_level, got.shape)[i])})"
             f": got {got[i]:.4g}, expected {exp[i]:.4g}")
    if np.isnan(g).any():
        return f"{where}. λ is NaN for {int(np.isnan(g).sum())} input(s): give NaN derivatives a finite level " \
               "(max_level), and clamp λ"
    if np.isinf(g).any():
        return f"{where}. λ is infinite for {int(np.isinf(g).sum())} input(s) (log2 0 = −∞, log2 ∞ = ∞): the clamp " \
               "is missing"
    if ((g < -1e-6) | (g > ml + 1e-6)).any():
        return f"{where}. λ is outside [0, max_level] for {int(((g < -1e-6) | (g > ml + 1e-6)).sum())} input(s): " \
               "the clamp is missing"
    nan_in = (np.isnan(np.asarray(dx, np.float64)).any(axis=1) | np.isnan(np.asarray(dy, np.float64)).any(axis=1))[bad]
    if nan_in.all():
        return f"{where}. NaN derivatives must give max_level: test isnan on dst_dx and dst_dy first (GLSL's max() " \
               "and clamp() may drop a NaN operand, so it never reaches a later isnan)"
    dxs, dys = _texel_derivatives(dx, dy, size)
    with np.errstate(all="ignore"):
        rho = np.maximum(np.hypot(dxs[:, 0], dxs[:, 1]), np.hypot(dys[:, 0], dys[:, 1]))[bad]
        squared = np.clip(2 * np.log2(rho) + b, 0, ml)
    if np.nanmean(np.abs(g - squared) < 1e-2) > 0.8:
        return f"{where}. λ is log2(ρ²), twice log2 ρ: with ρ² = u² + v², λ = ½·log2(ρ²)"
    e = exp[bad]
    for k in (1, -1):
        if np.mean(np.abs(g - np.clip(e + k, 0, ml)) < 1e-2) > 0.8:
            return f"{where}. λ is off by {k:+d} level everywhere"
    if np.mean(np.abs(g - np.clip(e - b, 0, ml)) < 1e-2) > 0.8:
        return f"{where}. the bias is not added"
    return f"{where}. outside GL's legal interval log2(max(m_u, m_v)) … log2(m_u + m_v) for {int(bad.sum())} input(s)"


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


def _rejected(got, exp: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, int | None]:
    """A probe's result (its first 4 components, float64), its rows farther than tol from exp, the first of them
    (None when every row is within tol)."""
    got = np.asarray(got, np.float64)[:, :4]
    bad = np.abs(got - exp).max(axis=1) > tol
    return got, bad, int(np.flatnonzero(bad)[0]) if bad.any() else None


def diagnose_sampler(levels, st, lam, wrap, got, tol, name: str) -> str:
    """If a mip sampler's rejected results match another level's bilinear sample, say which."""
    q = len(levels) - 1
    exp = (sample_mip_nearest if name == "sample_mip_nearest" else sample_trilinear)(levels, st, lam, wrap)
    got, bad, i = _rejected(got, exp, tol)
    if i is None:
        return ""
    head = (f"{name}(st={_t(st[i], 5)}, lambda={lam[i]:.4g}, wrap={wrap}): got "
            f"{_t(got[i], 4)}, expected {_t(exp[i], 4)}")
    for k in (1, -1):
        shifted = (sample_mip_nearest if name == "sample_mip_nearest" else sample_trilinear)(
            levels, st[bad], np.clip(lam[bad] + k, 0, q), wrap)
        if np.mean(np.abs(got[bad] - shifted).max(axis=1) <= tol) > 0.8:
            return f"{head}. The results are those of level λ {k:+d}: the level is off by one"
    if name == "sample_trilinear":
        for one in (sample_mip_nearest(levels, st[bad], np.clip(lam[bad], 0, q), wrap),
                    sample_trilinear(levels, st[bad], np.floor(np.clip(lam[bad], 0, q)), wrap)):
            if np.mean(np.abs(got[bad] - one).max(axis=1) <= tol) > 0.8:
                return f"{head}. The results are those of one level: blend levels ⌊λ⌋ and ⌊λ⌋ + 1 by frac(λ)"
    return f"{head}; {int(bad.sum())} of {len(st)} inputs differ by more than {tol}"


# --- RIP map ---------------------------------------------------------------------------------------------


def rip_levels(dx, dy, size, max_levels) -> np.ndarray:
    """Per-axis levels: λ_u = log2(max(|u_x|, |u_y|)), λ_v = log2(max(|v_x|, |v_y|)), each clamped."""
    dxs, dys = _texel_derivatives(dx, dy, size)
    with np.errstate(all="ignore"):
        m = np.stack([np.maximum(np.abs(dxs[:, 0]), np.abs(dys[:, 0])),
                      np.maximum(np.abs(dxs[:, 1]), np.abs(dys[:, 1]))], axis=1)
        lam = np.log2(m)
    lam = np.where(np.isnan(lam), np.asarray(max_levels, np.float64), lam)
    return np.clip(lam, 0, np.asarray(max_levels, np.float64))


def sample_rip(rip, st, dx, dy, wrap) -> np.ndarray:
    """Bilinear in each of the four RIP levels around (λ_u, λ_v), blended by their fractions."""
    qu, qv = len(rip[0]) - 1, len(rip) - 1
    h, w = rip[0][0].shape[:2]
    lam = rip_levels(dx, dy, np.array([w, h], np.float64), np.array([qu, qv], np.float64))
    iu, iv = np.floor(lam[:, 0]).astype(int), np.floor(lam[:, 1]).astype(int)
    fu, fv = (lam[:, 0] - iu)[:, None], (lam[:, 1] - iv)[:, None]
    out = np.zeros((len(st), rip[0][0].shape[2]))
    for n in range(len(st)):
        def at(i, j):
            return bilinear_level(rip[min(j, qv)][min(i, qu)], st[n:n + 1], wrap)[0]
        out[n] = ((1 - fv[n]) * ((1 - fu[n]) * at(iu[n], iv[n]) + fu[n] * at(iu[n] + 1, iv[n]))
                  + fv[n] * ((1 - fu[n]) * at(iu[n], iv[n] + 1) + fu[n] * at(iu[n] + 1, iv[n] + 1)))
    return out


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
    out = np.zeros((len(lo), img.shape[2]))
    for n in range(len(lo)):
        if wrap == 1:
            x0, y0 = np.clip(lo[n], 0, [w - 1, h - 1])
            x1, y1 = np.clip(hi[n], [x0 + 1, y0 + 1], [w, h])
            out[n] = img[y0:y1, x0:x1].mean(axis=(0, 1))
        else:
            xs = np.mod(np.arange(lo[n, 0], hi[n, 0]), w)
            ys = np.mod(np.arange(lo[n, 1], hi[n, 1]), h)
            out[n] = img[np.ix_(ys, xs)].mean(axis=(0, 1))
    return out


def diagnose_sat_box(image, lo, hi, got, tol) -> str:
    """sat_box(sat_lo, sat_hi, scale, lo, hi) vs the exact average of texels [lo, hi): names an unscaled sum or a
    shifted corner."""
    exp = np.stack([box_average(image, tuple(a), tuple(b)) for a, b in zip(lo, hi)])
    got, bad, i = _rejected(got, exp, tol)
    if i is None:
        return ""
    head = (f"sat_box(lo={_t(lo[i], 0)}, hi={_t(hi[i], 0)}): got {_t(got[i], 4)}, "
            f"expected {_t(exp[i], 4)}")
    area = ((hi[:, 0] - lo[:, 0]) * (hi[:, 1] - lo[:, 1]))[:, None]
    if np.mean(np.abs(got[bad] - exp[bad] * area[bad]).max(axis=1) <= tol * area[bad].max()) > 0.8:
        return f"{head}. That is the box's sum, not its average: divide by the area (x1 − x0)(y1 − y0)"
    h, w = image.shape[:2]
    img = np.asarray(image, np.float64)
    for d in ((-1, 0, 0, 0), (0, -1, 0, 0), (0, 0, -1, 0), (0, 0, 0, -1), (1, 0, 0, 0), (0, 1, 0, 0),
              (0, 0, 1, 0), (0, 0, 0, 1), (-1, -1, 0, 0), (0, 0, -1, -1), (1, 1, 0, 0), (0, 0, 1, 1),
              (-1, -1, -1, -1), (1, 1, 1, 1)):
        l2, h2 = lo + np.array(d[:2]), hi + np.array(d[2:])
        valid = (l2 >= 0).all(axis=1) & (h2[:, 0] <= w) & (h2[:, 1] <= h) & (h2 > l2).all(axis=1)
        rows = bad & valid
        if rows.sum() < 0.5 * bad.sum():
            continue
        sums = np.zeros_like(got)
        sums[rows] = np.stack([img[b[1]:c[1], b[0]:c[0]].sum(axis=(0, 1)) for b, c in zip(l2[rows], h2[rows])])
        for denom in (area, ((h2[:, 0] - l2[:, 0]) * (h2[:, 1] - l2[:, 1]))[:, None]):
            with np.errstate(all="ignore"):
                cand = sums / denom
            if np.mean(np.abs(got[rows] - cand[rows]).max(axis=1) <= tol) > 0.8:
                which = "lower-left (lo)" if any(d[:2]) else "upper-right (hi)"
                return (f"{head}. That is the average over a box whose {which} corner is shifted by "
                        f"{_t(d[:2] if any(d[:2]) else d[2:], 0)} texel: a corner is off by one texel. table[y, x] sums "
                        "the texels x' < x, y' < y: the box [x0, x1) × [y0, y1) uses table rows y0, y1 and columns x0, x1")
    return f"{head}; {int(bad.sum())} of {len(lo)} boxes differ by more than {tol}"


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


def seamless_gradients(uv: np.ndarray, width: int) -> Expectation:
    """What seamless_gradients must return for each input of quad_inputs' layout, (∂u/∂x, ∂v/∂x, ∂u/∂y, ∂v/∂y):
    u's steps across the quad taken the short way round the texture, d − round(d) ∈ [−½, ½] (u and u ± 1 are
    the same point), v's as they are. Within the float32 rounding of the inputs (fract and the ½ shift each
    round once): 8 ulps of the quad's largest |u|, |v| or 1."""
    c00, c10, c01 = quad_corners(uv, width)
    dx, dy = c10 - c00, c01 - c00
    dx[:, 0] -= np.round(dx[:, 0])
    dy[:, 0] -= np.round(dy[:, 0])
    value = np.column_stack([dx, dy])
    scale = np.maximum(np.abs(np.stack([c00, c10, c01])).max(axis=(0, 2)), 1.0)
    tol = (16 * EPS32 * scale)[:, None]
    return Expectation(value=value, low=value - tol, high=value + tol)


def diagnose_seamless_gradients(uv: np.ndarray, width: int, got: np.ndarray, ok: np.ndarray) -> list[tuple]:
    """Hints (mask, text) for seamless_gradients' rejected inputs (quad_inputs' layout), naming the mistake the
    pattern of wrong quads points at: the input's own jump kept, the larger fwidth taken, x and y swapped…"""
    c00, c10, c01 = quad_corners(uv, width)
    got = np.asarray(got, np.float64)
    exp = seamless_gradients(uv, width).value
    raw = np.column_stack([c10 - c00, c01 - c00])  # dFdx(uv), dFdy(uv) as they are

    def crosses(shift):  # fract(u + shift) jumps inside the quad (the input's three pixels and the fourth)
        f = [np.floor(c[:, 0] + shift) for c in (c00, c10, c01, c10 + c01 - c00)]
        return (f[0] != f[1]) | (f[0] != f[2]) | (f[0] != f[3])

    u1_jump, u2_jump = crosses(0.0), crosses(0.5)
    close = lambda x, y: np.abs(x - y) <= 1e-3
    bad = ~np.asarray(ok, bool)
    u_bad = bad & ~(close(got[:, 0], exp[:, 0]) & close(got[:, 2], exp[:, 2]))
    v_bad = bad & ~(close(got[:, 1], exp[:, 1]) & close(got[:, 3], exp[:, 3]))
    swapped = bad & close(got[:, [2, 3, 0, 1]], exp).all(axis=1)
    kept = u_bad & (np.abs(raw[:, [0, 2]]) > 0.5).any(axis=1) & close(got[:, [0, 2]], raw[:, [0, 2]]).all(axis=1)
    rate = lambda m: (u_bad & m).sum() / max(1, m.sum())
    hints = []
    if swapped.any():
        hints.append((swapped, "duv_dx and duv_dy are swapped: duv_dx = (∂u/∂x, ∂v/∂x), duv_dy = (∂u/∂y, ∂v/∂y)"))
    if v_bad.any():
        hints.append((v_bad & ~swapped, "v's derivatives are dFdx(uv.y) and dFdy(uv.y), as they are"))
    if kept.sum() > 0.5 * u_bad.sum():
        hints.append((kept, "the input's own jump is still in the derivatives: where u wraps, dFdx(u) ≈ ±1 (the "
                      "footprint seems to cover the whole texture); take u1 = fract(u) and u2 = fract(u + ½) − ½ and "
                      "the derivatives of the one whose fwidth is smaller"))
    elif rate(u1_jump) > 0.5 and rate(u2_jump) > 0.5:
        hints.append((u_bad & (u1_jump | u2_jump), "the u with the larger fwidth was taken: near a jump, the one that "
                      "wraps (dFdx ≈ ±1); take the derivatives of the one whose fwidth is smaller"))
    hints.append((u_bad, "the derivatives of the u whose fwidth = |dFdx| + |dFdy| is smaller (fwidth sees a jump "
                  "along y as well as along x)"))
    return hints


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
