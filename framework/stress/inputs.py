"""Building blocks of the stress inputs, shared by every assignment's groups: float32 neighbours one ulp either
side, textures of distinct HDR and negative values, st reduced exactly for the oracles, a filter's range."""

from __future__ import annotations

import numpy as np

F32 = np.float32
EPS = float(np.finfo(np.float32).eps)
INF = np.inf


def full(n: int, k: int, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """An (n, k) range [lo, hi] for every component."""
    return np.full((n, k), lo), np.full((n, k), hi)


def ulps(x: np.ndarray) -> np.ndarray:
    """x and its float32 neighbours one ulp either side; at 0 the smallest normals (±2⁻¹²⁶), since the device
    flushes denormal inputs to zero (the contracts take 0 or normal floats)."""
    x = np.asarray(x, F32)
    up, down = np.nextafter(x, F32(INF)), np.nextafter(x, F32(-INF))
    tiny = np.finfo(F32).tiny
    return np.concatenate([x, np.where(x == 0, tiny, up), np.where(x == 0, -tiny, down)]).astype(F32)


def texture(w: int, h: int, seed: int) -> np.ndarray:
    """Every texel distinct, HDR and negative values (−4 … 60) so a wrong texel or weight shows."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(-4.0, 60.0, (h, w, 4))).astype(F32)


def reduced(st: np.ndarray, wrap: np.ndarray) -> np.ndarray:
    """st with the same result, exactly: REPEAT is periodic (mod 1, exact), CLAMP constant outside [−1, 2]."""
    st = np.asarray(st, np.float64)
    return np.where(wrap[:, None] == 0, np.mod(st, 1.0), np.clip(st, -1.0, 2.0))


def value_range(img: np.ndarray, rows: int) -> tuple[np.ndarray, np.ndarray, float]:
    """A filter's results lie between the image's smallest and largest values (convex weights), within a few
    ulps of rounding: (low, high) per row and channel, and the range itself (the samplers' error unit)."""
    slack = 8 * EPS * float(np.abs(img).max())
    low, high = float(img.min()), float(img.max())
    return np.full((rows, 4), low - slack), np.full((rows, 4), high + slack), high - low
