"""Probe inputs: grids that reach the places where mappings and samplers go wrong (seam, poles, axis,
y = ±0, negatives, large coordinates, texel boundaries). float32, as the probe passes them."""

from __future__ import annotations

import numpy as np

F = np.float32


def circle(n: int = 64, radii=(1.0,), zs=(-1.0, -0.3, 0.0, 0.7, 1.0)) -> np.ndarray:
    """Points around the z axis: n angles (including the four axes exactly), each radius and height."""
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    pts = []
    for r in radii:
        for z in zs:
            pts.append(np.stack([r * np.cos(a), r * np.sin(a), np.full_like(a, z)], axis=1))
    p = np.concatenate(pts).astype(F)
    p[np.abs(p) < 1e-6] = 0.0  # the axes exactly
    return p


def seam(radii=(1.0, 2.5)) -> np.ndarray:
    """Around the seam (+x, y ≈ 0) and the opposite side (−x): y = +0, −0, ±tiny, ±small."""
    ys = np.array([0.0, -0.0, 1e-7, -1e-7, 1e-3, -1e-3, 0.05, -0.05], dtype=F)
    pts = [[sx * r, y, z] for r in radii for sx in (1.0, -1.0) for y in ys for z in (-0.5, 0.25)]
    return np.array(pts, dtype=F)


def axis() -> np.ndarray:
    """On the z axis (r = 0): u is free, v is not."""
    return np.array([[0.0, 0.0, z] for z in (-1.0, -0.5, 0.0, 0.5, 1.0)] + [[-0.0, -0.0, 0.3]], dtype=F)


def sphere(n: int = 48, rings: int = 13, radii=(1.0,)) -> np.ndarray:
    """Points on spheres: rings of latitude from pole to pole (both poles exactly), n longitudes."""
    th = np.linspace(0.0, np.pi, rings)
    ph = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    pts = []
    for r in radii:
        pts.append(np.stack([r * np.sin(T) * np.cos(P), r * np.sin(T) * np.sin(P), r * np.cos(T)], -1).reshape(-1, 3))
    p = np.concatenate(pts).astype(F)
    p[np.abs(p) < 1e-6] = 0.0
    return p


def near_poles(radii=(1.0, 3.0)) -> np.ndarray:
    """Just off the poles, where acos(z/r) loses its precision in float32."""
    eps = np.array([1e-4, 1e-3, 1e-2], dtype=np.float64)
    pts = [[e * r * c, e * r * s, sz * r * np.sqrt(1 - e * e)] for r in radii for e in eps
           for c, s in ((1, 0), (0, 1), (-0.6, -0.8)) for sz in (1.0, -1.0)]
    return np.array(pts, dtype=F)


def square(n: int = 9, extent: float = 1.0) -> np.ndarray:
    g = np.linspace(-extent, extent, n)
    X, Y = np.meshgrid(g, g)
    return np.stack([X.ravel(), Y.ravel(), np.linspace(-1, 1, X.size)], 1).astype(F)


def tiling(rng_seed: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(uv, s, n): negatives, texel boundaries (k / (s·n)), fractions of a period, large uv."""
    rng = np.random.default_rng(rng_seed)
    ns = np.array([[4, 4], [8, 2], [5, 3], [16, 16]], dtype=F)
    ss = np.array([[1, 1], [2, 3], [0.5, 1.5], [4, 4]], dtype=F)
    uv, s, n = [], [], []
    for nn, sv in zip(ns, ss):
        k = np.arange(-9, 10, dtype=np.float64)
        boundary = np.stack([(k + 0.5) / (sv[0] * nn[0]), (k + 0.25) / (sv[1] * nn[1])], 1)
        rand = rng.uniform(-3, 3, size=(40, 2))
        for block in (boundary, rand):
            uv.append(block)
            s.append(np.broadcast_to(sv, block.shape))
            n.append(np.broadcast_to(nn, block.shape))
    return (np.concatenate(uv).astype(F), np.concatenate(s).astype(F), np.concatenate(n).astype(F))


def wrap_indices() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(i, n, mode): indices −2n … 2n for sizes 1, 3, 4, 7, both modes."""
    i, n, m = [], [], []
    for size in (1, 3, 4, 7):
        k = np.arange(-2 * size - 1, 2 * size + 2)
        for mode in (0, 1):
            i.append(np.stack([k, k[::-1]], 1))
            n.append(np.tile([size, size + 1], (len(k), 1)))
            m.append(np.full(len(k), mode))
    return (np.concatenate(i).astype(F), np.concatenate(n).astype(F), np.concatenate(m).astype(F))


def texture(w: int = 5, h: int = 4, seed: int = 7) -> np.ndarray:
    """A small float texture (GL layout: row 0 is t = 0) with distinct texels, alpha 1."""
    rng = np.random.default_rng(seed)
    img = rng.uniform(0, 1, size=(h, w, 4)).astype(F)
    img[..., 3] = 1.0
    return img


def sample_points(w: int = 5, h: int = 4, extent: float = 1.0, seed: int = 3) -> np.ndarray:
    """st on texel centres, texel edges, thirds of texels, outside [0, 1] (negatives too) and random."""
    rng = np.random.default_rng(seed)
    fr = np.array([0.0, 1 / 3, 0.5, 0.75])
    u = np.concatenate([(np.arange(-w - 1, 2 * w + 1) + f) / w for f in fr])
    v = np.concatenate([(np.arange(-h - 1, 2 * h + 1) + f) / h for f in fr])
    rows = [np.stack([u, np.resize(v, u.size)], 1), np.stack([np.resize(u[::-1], v.size), v], 1),
            rng.uniform(-extent, 1 + extent, size=(64, 2))]
    return np.concatenate(rows).astype(F)
