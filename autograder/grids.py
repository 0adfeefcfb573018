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


# --- 03_prefiltering ---------------------------------------------------------------------------------------


def level_inputs(dx, dy, size, bias, max_level) -> tuple[np.ndarray, np.ndarray]:
    """mip_level's two probe arguments: (dst_dx, dst_dy) and (size, bias, max_level), float32."""
    a0 = np.hstack([np.asarray(dx), np.asarray(dy)]).astype(F)
    a1 = np.column_stack([size, bias, max_level]).astype(F)
    return a0, a1


def axis_aligned_levels(size: int = 256, ks=range(-3, 11), biases=(0.0,), max_level: float = 8.0):
    """Derivatives along u or v only, ρ = 2^k texels exactly: λ = k + bias (then clamped), no legal range."""
    dx, dy, b = [], [], []
    for k in ks:
        for bias in biases:
            r = 2.0**k / size
            for d in (((r, 0), (0, 0)), ((0, 0), (0, -r)), ((0, r), (r / 4, 0)), ((-r, 0), (0, r / 2))):
                dx.append(d[0])
                dy.append(d[1])
                b.append(bias)
    n = len(b)
    return (np.array(dx, np.float64), np.array(dy, np.float64), np.full((n, 2), float(size)), np.array(b),
            np.full(n, max_level))


def mip_sampler_points(w: int, h: int, n: int = 600, extent: float = 1.0, lam_range=(-1.0, 7.0), seed: int = 21):
    """(st, λ) for sample_mip_nearest and sample_trilinear: random st (outside [0, 1] too) and λ, plus λ on
    the nearest-mip rounding points k + ½ and on integers, below 0 and beyond the last level."""
    rng = np.random.default_rng(seed)
    st = rng.uniform(-extent, 1 + extent, (n, 2))
    lam = rng.uniform(*lam_range, n)
    special = np.array([-4.0, -0.5, 0.0, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.5, 5.0, 9.0, 40.0])
    st2 = rng.uniform(0, 1, (len(special), 2))
    return (np.concatenate([st, st2]).astype(F), np.concatenate([lam, special]).astype(F))


def rip_footprints(w: int, h: int, n: int = 500, seed: int = 5):
    """(st, dx, dy): axis-aligned footprints, u and v scales apart, from magnification to past the last level."""
    rng = np.random.default_rng(seed)
    st = rng.uniform(-1, 2, (n, 2))
    su, sv = 2.0 ** rng.uniform(-2, 7, n) / w, 2.0 ** rng.uniform(-2, 6, n) / h
    dx = np.column_stack([su, np.zeros(n)]) * rng.choice([-1, 1], (n, 1))
    dy = np.column_stack([np.zeros(n), sv])
    return st.astype(F), dx.astype(F), dy.astype(F)


def image(w: int, h: int, seed: int = 0) -> np.ndarray:
    """A random linear RGBA float32 image (GL layout) for the numpy hooks and the samplers."""
    return np.random.default_rng(seed).random((h, w, 4), dtype=np.float32)
