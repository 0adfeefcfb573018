"""The exact area of convex polygons inside each pixel of an image, in float64 (the bench's closed-form truths).

Green's theorem: for a pixel [c, c + 1] × [r, r + 1] and F(x, y) = [c ≤ x ≤ c + 1]·(clamp(y, r, r + 1) − r),
∮_∂P F dx = −∫∫_P ∂F/∂y dA = −area(P ∩ pixel) for a counter-clockwise P. The boundary integral is a sum over P's
edges, each computed in closed form (y is linear in x along an edge; ∫ (clamp(y, r, r + 1) − r) dy has the
antiderivative _ramp), and an edge contributes its whole width Δx to every pixel row below it: those are summed
with a running sum down each column instead of pair by pair. No sampling: exact up to float64 rounding."""

from __future__ import annotations

import numpy as np

CHUNK = 400_000  # (edge, column) pairs a batch: bounds the memory of the row expansion


def _ramp(y: np.ndarray, r: np.ndarray) -> np.ndarray:
    """∫_r^y (clamp(η, r, r + 1) − r) dη: 0 below r, (y − r)²/2 inside the row, ½ + (y − r − 1) above it."""
    t = y - r
    return np.where(t <= 0, 0.0, np.where(t < 1, 0.5 * t * t, t - 0.5))


def _orientation(polygons: np.ndarray) -> np.ndarray:
    """(n,) +1 for counter-clockwise polygons (shoelace area > 0), −1 for clockwise, 0 for degenerate ones."""
    x, y = polygons[..., 0], polygons[..., 1]
    return np.sign(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))


def area_inside_pixels(polygons: np.ndarray, weights: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(H, W): Σ_k weights[k]·area(polygon_k ∩ pixel), pixel (c, r) = [c, c + 1] × [r, r + 1] (r = 0 at y = 0).

    polygons: (n, K, 2) convex polygons in pixel units, K vertices each (repeat a vertex to pad: a zero-length edge
    adds nothing); weights: (n,)."""
    w, h = size
    sign = _orientation(polygons) * weights  # area = −orientation · ∮ F dx
    a = polygons.reshape(-1, 2)
    b = np.roll(polygons, -1, axis=1).reshape(-1, 2)
    s = np.repeat(sign, polygons.shape[1])
    keep = (a[:, 0] != b[:, 0]) & (s != 0)  # a vertical edge has dx = 0: nothing to add
    a, b, s = a[keep], b[keep], s[keep]
    lo, hi = np.minimum(a[:, 0], b[:, 0]), np.maximum(a[:, 0], b[:, 0])
    first = np.clip(np.floor(lo), 0, w).astype(np.int64)
    last = np.clip(np.ceil(hi), 0, w).astype(np.int64)  # columns [first, last)
    count = last - first
    out = np.zeros((h + 1, w))
    below = np.zeros((h + 1, w))  # below[r, c]: whole widths added to rows [0, r) of column c (a running sum)
    edges = np.repeat(np.arange(len(a)), count)
    columns = np.arange(len(edges)) - np.repeat(np.cumsum(count) - count, count) + np.repeat(first, count)
    for start in range(0, len(edges), CHUNK):
        e, c = edges[start:start + CHUNK], columns[start:start + CHUNK]
        xa, ya, xb, yb = a[e, 0], a[e, 1], b[e, 0], b[e, 1]
        slope = (yb - ya) / (xb - xa)
        u0, u1 = np.maximum(np.minimum(xa, xb), c), np.minimum(np.maximum(xa, xb), c + 1.0)
        y0, y1 = ya + slope * (u0 - xa), ya + slope * (u1 - xa)
        direction = np.sign(xb - xa) * s[e]  # ∮ runs from a to b; u0 < u1 always
        width = (u1 - u0) * direction
        low, high = np.minimum(y0, y1), np.maximum(y0, y1)
        r_lo = np.clip(np.floor(low), 0, h).astype(np.int64)
        r_hi = np.clip(np.ceil(high), 0, h).astype(np.int64)
        np.add.at(below, (r_lo, c), width)  # rows [0, r_lo): the whole width (the running sum below)
        n = np.maximum(r_hi - r_lo, 0)
        pair = np.repeat(np.arange(len(e)), n)
        rows = np.arange(len(pair)) - np.repeat(np.cumsum(n) - n, n) + np.repeat(r_lo, n)
        flat = np.abs(y1 - y0) < 1e-12  # a level piece: the integrand is constant
        mid = np.clip(0.5 * (y0 + y1)[pair] - rows, 0.0, 1.0) * (u1 - u0)[pair]
        with np.errstate(divide="ignore", invalid="ignore"):
            ramp = (_ramp(y1[pair], rows) - _ramp(y0[pair], rows)) / slope[pair]
        part = np.where(flat[pair], mid, ramp) * direction[pair]
        np.add.at(out, (rows, c[pair]), part)
    running = np.cumsum(below[::-1], axis=0)[::-1]  # running[r] = Σ below[r' > r]: rows r < r_lo get the width
    total = out[:h] + running[1:h + 1]
    return -total
