"""Probe inputs every assignment's grids build on: float32 point sets (circles, spheres, squares), images, signed
zeros, one-ulp neighbours, the values just below 0 where REPEAT's wrap rounds up. float32, as the probe passes them.
Each assignment's own grids (seam, texel edges, level boundaries…) are in its folder's grids.py."""

from __future__ import annotations

import itertools

import numpy as np

F = np.float32


# Just below 0 by more than a denormal (a GPU flushes those to −0): where REPEAT's mod(x, n) and fract(x) round
# up to n and 1 in float32.
JUST_BELOW_ZERO = np.array([-np.finfo(F).tiny, -1e-30, -1e-9, -2.0**-24], dtype=F)


def ulp_either_side(x) -> np.ndarray:
    """float32 x and its neighbours one ulp below and above, (3·len(x),)."""
    x = np.asarray(x, dtype=F)
    return np.concatenate([np.nextafter(x, F(-np.inf)), x, np.nextafter(x, F(np.inf))])


def signed_zeros(nonzero=(-0.6, 1.3)) -> np.ndarray:
    """Points with every non-empty set of axes at +0 or −0, the other axes at each of `nonzero`: every sign of
    zero on every axis, in every combination with nonzero others."""
    pts = []
    for zeroed in itertools.product((False, True), repeat=3):
        if not any(zeroed):
            continue
        choices = [(0.0, -0.0) if z else nonzero for z in zeroed]
        pts.extend(itertools.product(*choices))
    return np.array(pts, dtype=F)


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


def square(n: int = 9, extent: float = 1.0) -> np.ndarray:
    g = np.linspace(-extent, extent, n)
    X, Y = np.meshgrid(g, g)
    return np.stack([X.ravel(), Y.ravel(), np.linspace(-1, 1, X.size)], 1).astype(F)


def texture(w: int = 5, h: int = 4, seed: int = 7) -> np.ndarray:
    """A small float texture (GL layout: row 0 is t = 0) with distinct texels, alpha 1."""
    rng = np.random.default_rng(seed)
    img = rng.uniform(0, 1, size=(h, w, 4)).astype(F)
    img[..., 3] = 1.0
    return img


def image(w: int, h: int, seed: int = 0) -> np.ndarray:
    """A random linear RGBA float32 image (GL layout) for the numpy hooks and the samplers."""
    return np.random.default_rng(seed).random((h, w, 4), dtype=np.float32)
